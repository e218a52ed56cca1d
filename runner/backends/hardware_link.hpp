#pragma once
// The robot at the other end of a UDP link (hardware/ wire protocol) as a
// TickBackend, so the closed loop runs the same code as on the simulator:
//   connect(): hello until the robot answers with its first sensor packet
//   read():    the next sensor packet (a newer sequence than the last), waiting
//              at most `timeout`; a robot that stops answering throws LinkLost
//   write():   one command packet
//   advance(): nothing: the robot keeps its own clock and answers each
//              command with one sensor packet after its next servo tick, so
//              the robot paces the loop
// Packets that fail to decode, or repeat an old sequence, are counted and
// skipped. read/write/advance allocate nothing.

#include <array>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <vector>

#include "backend.hpp"
#include "common/signals.hpp"
#include "hardware/udp_link.hpp"
#include "hardware/wire_format.hpp"

namespace pab::runner {

// The robot stopped answering (or never did): what, and since when.
struct LinkLost : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct HardwareLinkParams {
  hardware::Endpoint robot;
  std::uint16_t local_port = 0;
  double time_step = 1.0 / 1500.0;  // s, the robot's control period
  double timeout = 0.1;             // s, see HardwareRunConfig
  double connect_timeout = 5.0;     // s
  double hello_period = 0.1;        // s
};

// What the link saw, for summary.json.
struct LinkStats {
  std::uint64_t received = 0;        // sensor packets used
  std::uint64_t stale = 0;           // an old or repeated sequence or robot time, skipped
  std::uint64_t undecodable = 0;     // failed to decode, skipped
  hardware::DecodeStatus last_error = hardware::DecodeStatus::Ok;
  std::uint64_t sent = 0;            // command packets
  std::uint64_t unacknowledged = 0;  // sensor packets whose acked command is not the last one sent
};

class HardwareLink final : public TickBackend {
 public:
  // `shape`: the robot file's joints and LEDs; packets of another shape are refused.
  HardwareLink(const HardwareLinkParams& params, hardware::PacketShape shape);

  // Says hello until the first sensor packet arrives; read() returns it first.
  // Throws LinkLost naming the robot's address if none came within
  // connect_timeout, or if the robot speaks another shape (joints, LEDs).
  void connect();

  double timeStep() const override { return params_.time_step; }
  void read(SensorData& sensors) override;
  void write(const JointCommand& command) override;
  void advance() override {}
  // Tells the robot the run is over (it goes to its safe state). Best effort,
  // once per connection; the destructor says it if nobody did (a run ended
  // by an exception still lets the robot go).
  void goodbye();
  ~HardwareLink() override;

  const LinkStats& stats() const { return stats_; }
  SensorData makeSensorData() const;

 private:
  // Waits up to `timeout` for a decodable sensor packet newer than the last; false on timeout.
  bool receiveNext(SensorData& sensors, double timeout);
  std::string robotName() const;

  HardwareLinkParams params_;
  hardware::PacketShape shape_;
  hardware::UdpLink link_;
  std::vector<std::uint8_t> in_, out_;
  std::uint32_t last_sequence_ = 0;
  double last_time_ = 0.0;  // s, robot clock of the last packet used
  bool have_sequence_ = false;
  std::uint32_t command_sequence_ = 0;
  JointCommand idle_command_;  // the hello's payload: zeros, never applied
  SensorData pending_;         // connect()'s first packet, returned by the first read()
  bool has_pending_ = false;
  bool connected_ = false;  // connect() succeeded and no goodbye since
  LinkStats stats_;
};

}  // namespace pab::runner
