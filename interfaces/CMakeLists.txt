# vtr_interfaces: the flight-side plain types and codecs (sensor frames and their truth records,
# robot commands and feedback, the Peregrine codec, lens distortion and pixel rays). No simulator
# dependency: perception, controllers, sensors and an onboard process all link it.
vtr_library(vtr_interfaces boom.cc lens_distortion.cc multicopter.cc peregrine_codec.cc
  peregrine_host.cc pixel_ray.cc serial_port.cc udp_socket.cc vehicle_link.cc)
target_link_libraries(vtr_interfaces PUBLIC Eigen3::Eigen)
