// vtr-onboard: the flight code as its own process (SIL/HIL). It is the host of a Peregrine flash
// LiDAR (seed 002 Sec. 3.2) - vtr's bridge in a SIL run, the real camera on the vehicle - and
// drives the vehicle over the serial-style command link (UDP or a serial line). Links only
// flight-side code (vtr_onboard: interfaces, perception, controllers).
//
//   vtr-onboard --config out/run/onboard.json
//   vtr-onboard --config onboard.json --camera 192.168.0.40:4950        (a real camera)
//   vtr-onboard --config onboard.json --serial /dev/ttyACM0 --baud 115200 (an Arduino)
//
// Exit codes: 0 the vehicle ended the run, 1 a runtime error (link lost, timeout, the run
// failed), 2 bad input (command line or configuration file), 130 interrupted.
#include <CLI/CLI.hpp>

#include <atomic>
#include <csignal>
#include <fstream>
#include <iostream>
#include <sstream>

#include "interfaces/udp_socket.h"
#include "onboard/onboard_config.h"
#include "onboard/onboard_host.h"

namespace {

std::atomic<bool> g_stop{false};

extern "C" void on_signal(int) {
  g_stop.store(true);
}

// "ADDRESS:PORT" or "ADDRESS" (the port stays) into an endpoint; false when malformed.
bool parse_endpoint(const std::string& text, vtr::UdpEndpoint& endpoint) {
  const std::size_t colon = text.rfind(':');
  std::string address = text.substr(0, colon);
  if (colon != std::string::npos) {
    const std::string port = text.substr(colon + 1);
    if (port.empty() || port.size() > 5 ||
        port.find_first_not_of("0123456789") != std::string::npos)
      return false;
    const long value = std::stol(port);
    if (value < 1 || value > 65535) return false;
    endpoint.port = static_cast<std::uint16_t>(value);
  }
  if (!vtr::is_ipv4_address(address)) return false;
  endpoint.address = address;
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "vtr-onboard: the flight code as its own process, host of a Peregrine flash LiDAR "
      "and driver of the vehicle link"};
  std::string config_path, camera, vehicle, serial, clock;
  int baud = 0;
  app.add_option("--config", config_path, "onboard.json (vtr writes one into each SIL run)")
      ->required();
  app.add_option("--camera", camera,
                 "camera ADDRESS[:PORT] (IPv4), overrides camera.camera; a camera off this machine "
                 "makes the host socket listen on every interface");
  app.add_option("--vehicle", vehicle, "vehicle ADDRESS[:PORT] on UDP, overrides vehicle.address");
  app.add_option("--serial", serial, "vehicle link on this serial device instead of UDP");
  app.add_option("--baud", baud, "serial baud rate (default from the file, 115200)");
  app.add_option("--clock", clock, "lockstep (SIL) or wall (hardware), overrides clock")
      ->check(CLI::IsMember({"lockstep", "wall"}));
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  std::ifstream in(config_path, std::ios::binary);
  if (!in) {
    std::cerr << "vtr-onboard: cannot read " << config_path << "\n";
    return 2;
  }
  std::ostringstream text;
  text << in.rdbuf();
  vtr::OnboardConfig config;
  try {
    config = vtr::parse_onboard_config(text.str(), config_path);
  } catch (const vtr::OnboardConfigError& e) {
    std::cerr << "vtr-onboard: " << e.what() << "\n";
    return 2;
  }
  if (!camera.empty() && !parse_endpoint(camera, config.camera.camera)) {
    std::cerr << "vtr-onboard: --camera: expected ADDRESS[:PORT], got '" << camera << "'\n";
    return 2;
  }
  if (!vehicle.empty() && !parse_endpoint(vehicle, config.vehicle.address)) {
    std::cerr << "vtr-onboard: --vehicle: expected ADDRESS[:PORT], got '" << vehicle << "'\n";
    return 2;
  }
  if (!serial.empty()) {
    config.vehicle.link = "serial";
    config.vehicle.device = serial;
  }
  if (baud != 0) config.vehicle.baud = baud;
  if (!clock.empty()) config.clock = clock;
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  try {
    const vtr::OnboardRunSummary summary = vtr::run_onboard(config, std::cerr, g_stop);
    if (g_stop.load()) return 130;
    return summary.exit_code;
  } catch (const std::exception& e) {
    std::cerr << "vtr-onboard: " << e.what() << "\n";
    return 1;
  }
}
