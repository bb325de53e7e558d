// Files of a recorded flash-LiDAR frame: the images behind the .npy files, PNG previews and the
// Base64 text of its UDP payloads (the .npy and PCD codecs are engine/array_io.h).
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "engine/array_io.h"
#include "interfaces/frames.h"
#include "sensors/png_encoder.h"

namespace vtr {

/// Jet-like colour of a normalised range s in [0, 1] (near = red, far = blue) into rgb[0..2].
void range_colour(double s, unsigned char* rgb);

/// Range as float32 with NaN where there is no return (what *_range.npy holds).
std::vector<float> lidar_range_image(const FlashLidarFrame& frame);
/// Intensity as float32 counts with NaN where there is no return (*_intensity.npy).
std::vector<float> lidar_intensity_image(const FlashLidarFrame& frame);

/// PNG bytes of the range colour-coded from 0 (red) to max_range_m (blue) like seed 000
/// Fig. 14d; black = no return.
std::string lidar_range_png(const FlashLidarFrame& frame, double max_range_m);
/// PNG bytes of the intensity, grey 0..4095 counts; black = no return.
std::string lidar_intensity_png(const FlashLidarFrame& frame);

/// RFC 4648 Base64 (standard alphabet, '=' padding, no line breaks) of `bytes`: how seed 002
/// Sec. 3.8's logger stored each Peregrine UDP payload.
std::string base64_text(const std::string& bytes);

}  // namespace vtr
