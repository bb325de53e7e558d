#include "sensors/peregrine_bridge_params.h"

#include "interfaces/udp_socket.h"

namespace vtr {

void visit_params(ParamVisitor& v, PeregrineBridgeParams& p) {
  v.choice("protocol", p.protocol, {"none", "peregrine_udp"},
           "none: frames stay in vtr; peregrine_udp: vtr also plays the Peregrine camera on a UDP "
           "socket (seed 002 Sec. 3.2: Table 2 configuration, Table 3 one-shot / run-at-rate / "
           "terminate, a frame as the codec's packets); the published frame is then what goes on "
           "the wire (range in 2^-6 ft, 12-bit intensity)");
  v.text("camera_address", p.camera_address,
         "IPv4 address the camera socket binds to (loopback unless given)");
  v.integer("camera_port", p.camera_port, "",
            "camera socket port; 0 = the OS picks (see bridge.json)")
      .within(0, 65535);
  v.text("host_address", p.host_address, "IPv4 address of the host that frames are sent to");
  v.integer("host_port", p.host_port, "",
            "host port frames are sent to; 0 = the sender of Table 2 message 1 (host port "
            "addresses)")
      .within(0, 65535);
  v.number("loss_probability", p.loss_probability, "", "each packet is dropped with this chance")
      .within(0, 1);
  v.number("duplicate_probability", p.duplicate_probability, "",
           "each packet is sent twice with this chance")
      .within(0, 1);
  v.number("reorder_probability", p.reorder_probability, "",
           "each packet is swapped with the next one of its frame with this chance")
      .within(0, 1);
  v.number("delay_s", p.delay_s, "s", "wall-clock delay of every packet").within(0, 10);
  v.number("delay_jitter_s", p.delay_jitter_s, "s", "plus a uniform draw in [0, this)")
      .within(0, 10);
  if (v.parsing()) {
    v.require(is_ipv4_address(p.camera_address), "camera_address",
              "must be an IPv4 address such as 127.0.0.1, got '" + p.camera_address + "'");
    v.require(is_ipv4_address(p.host_address), "host_address",
              "must be an IPv4 address such as 127.0.0.1, got '" + p.host_address + "'");
  }
}

}  // namespace vtr
