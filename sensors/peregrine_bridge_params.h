// The `bridge:` mapping of a flash-LiDAR sensor: vtr plays the Peregrine camera on a UDP socket
// (seed 002 Sec. 3.2, Tables 2-3) so that a separate host process (vtr-onboard, or any host
// written against the camera's protocol) receives the frames; optional network faults.
#pragma once

#include <cstdint>
#include <string>

#include "engine/params.h"

namespace vtr {

/// Resolved bridge settings. protocol "none" = no bridge.
struct PeregrineBridgeParams {
  std::string protocol = "none";             ///< "none" or "peregrine_udp"
  std::string camera_address = "127.0.0.1";  ///< address the camera socket binds to (loopback)
  std::int64_t camera_port = 4950;           ///< camera socket port; 0 = the OS picks one
  std::string host_address = "127.0.0.1";    ///< host that frames go to (with host_port)
  std::int64_t host_port = 0;     ///< host port frames go to; 0 = the sender of Table 2 message 1
  double loss_probability = 0.0;  ///< each packet is dropped with this chance, 0..1
  double duplicate_probability = 0.0;  ///< each packet is sent twice with this chance, 0..1
  double reorder_probability = 0.0;    ///< each packet swaps with the next one, 0..1
  double delay_s = 0.0;                ///< wall-clock delay of every packet, seconds
  double delay_jitter_s = 0.0;         ///< plus a uniform draw in [0, this), seconds
  /// True when a bridge is configured.
  bool enabled() const { return protocol != "none"; }
};

/// Every key of the `bridge:` mapping, with unit, default, bounds and doc.
void visit_params(ParamVisitor& v, PeregrineBridgeParams& p);

}  // namespace vtr
