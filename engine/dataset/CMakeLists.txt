vtr_library(vtr_dataset bop_dataset_writer.cc dataset_card.cc dataset_writer.cc
  native_dataset_writer.cc)
# vtr_sensors for its PNG encoder (sensors/png_encoder.h) only: camera images and BOP's 16-bit
# depth and masks. The core never links the tools (vtr_check_core_links_no_tools).
target_link_libraries(vtr_dataset PUBLIC vtr_engine vtr_sweep PRIVATE vtr_sensors)
# COCO and YOLO writers and the image augmentation (issue 20 item 6); OpenCV for the blur and the
# colour conversions of the augmentation.
find_package(OpenCV REQUIRED COMPONENTS core imgproc)
target_sources(vtr_dataset PRIVATE coco_dataset_writer.cc yolo_dataset_writer.cc
  image_augmentation.cc)
target_link_libraries(vtr_dataset PRIVATE opencv_core opencv_imgproc)
