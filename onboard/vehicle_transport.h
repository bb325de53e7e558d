// The byte transport under the vehicle link (interfaces/vehicle_link.h): UDP datagrams to the
// vehicle (vtr in a SIL run, or a vehicle computer on the network) or a serial line (an Arduino
// motion controller, seed 000 Sec. 3.2; a /dev/pts pseudo-terminal shows the same framing works).
#pragma once

#include <memory>
#include <string>
#include <string_view>

#include "onboard/onboard_config.h"

namespace vtr {

/// Sends and receives the link's bytes.
class VehicleTransport {
 public:
  virtual ~VehicleTransport() = default;
  /// Sends bytes (one datagram on UDP); false with *error on failure.
  virtual bool send(std::string_view bytes, std::string* error) = 0;
  /// Waits up to timeout_ms for bytes (UDP: one datagram); "" on timeout. *closed: the other end
  /// is gone (serial).
  virtual std::string receive(int timeout_ms, bool* closed) = 0;
  /// Where the bytes go ("udp 127.0.0.1:4952", "serial /dev/ttyACM0 at 115200").
  virtual std::string describe() const = 0;
  /// True when each receive() returns one whole datagram (UDP): its frames are decoded on their
  /// own, so that a damaged datagram cannot hold back the next one; false for a byte stream.
  virtual bool datagrams() const = 0;
};

/// Opens the transport of `vehicle`; throws std::runtime_error with a clear message on failure.
std::unique_ptr<VehicleTransport> open_vehicle_transport(const OnboardVehicleConfig& vehicle);

}  // namespace vtr
