#include "onboard/vehicle_transport.h"

#include <stdexcept>

#include "interfaces/serial_port.h"
#include "interfaces/udp_socket.h"

namespace vtr {
namespace {

class UdpVehicleTransport final : public VehicleTransport {
 public:
  UdpVehicleTransport(UdpSocket socket, UdpEndpoint vehicle)
      : socket_(std::move(socket)), vehicle_(std::move(vehicle)) {}
  bool send(std::string_view bytes, std::string* error) override {
    return socket_.send_to(bytes, vehicle_, error);
  }
  std::string receive(int timeout_ms, bool* closed) override {
    if (closed) *closed = false;
    UdpEndpoint from;
    for (std::optional<std::string> d = socket_.receive(timeout_ms, &from); d;
         d = socket_.receive(0, &from)) {
      if (from == vehicle_) return *d;  // datagrams from anyone else are not the vehicle's
    }
    return "";
  }
  std::string describe() const override { return "udp " + vehicle_.text(); }
  bool datagrams() const override { return true; }

 private:
  UdpSocket socket_;
  UdpEndpoint vehicle_;
};

class SerialVehicleTransport final : public VehicleTransport {
 public:
  SerialVehicleTransport(SerialPort port, std::string description)
      : port_(std::move(port)), description_(std::move(description)) {}
  bool send(std::string_view bytes, std::string* error) override {
    return port_.write_all(bytes, error);
  }
  std::string receive(int timeout_ms, bool* closed) override {
    return port_.read_some(timeout_ms, closed);
  }
  std::string describe() const override { return description_; }
  bool datagrams() const override { return false; }

 private:
  SerialPort port_;
  std::string description_;
};

}  // namespace

std::unique_ptr<VehicleTransport> open_vehicle_transport(const OnboardVehicleConfig& vehicle) {
  std::string error;
  if (vehicle.link == "serial") {
    std::optional<SerialPort> port = SerialPort::open(vehicle.device, vehicle.baud, &error);
    if (!port) throw std::runtime_error("vehicle link: " + error);
    return std::make_unique<SerialVehicleTransport>(
        std::move(*port), "serial " + vehicle.device + " at " + std::to_string(vehicle.baud));
  }
  // The local socket: loopback for a loopback vehicle, every interface otherwise.
  const bool loopback = is_loopback_address(vehicle.address.address);
  std::optional<UdpSocket> socket =
      UdpSocket::bind({loopback ? "127.0.0.1" : "0.0.0.0", 0}, &error);
  if (!socket) throw std::runtime_error("vehicle link: " + error);
  return std::make_unique<UdpVehicleTransport>(std::move(*socket), vehicle.address);
}

}  // namespace vtr
