#pragma once
// The robot at the other end of a UDP link (hardware/ wire protocol) as a
// TickBackend, so the closed loop runs the same code as on the simulator:
//   connect(): hello until the robot answers with its first sensor packet
//   read():    the next sensor packet (a newer sequence and robot time than
//              the last, acknowledging the last command sent), waiting at
//              most `timeout`; every `resend_periods` control periods without
//              one, the last command is sent again with its own sequence (a
//              lost datagram costs a few ticks, not the run); a robot that
//              stops answering throws LinkLost
//   write():   one command packet
//   advance(): nothing: the robot keeps its own clock and answers each
//              command with one sensor packet after its next servo tick, so
//              the robot paces the loop
// The robot's clock counts from when its side started (hardware/README.md);
// SensorData::time (and mocap_time) are given from the first sensor packet
// of the session on, so the controller's startup (release_time) starts at
// the connection. Packets that fail to decode, repeat an old sequence or
// robot time, or acknowledge an older command, are counted and skipped.
// read/write/advance allocate nothing.

#include <array>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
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
  int resend_periods = 3;           // control periods, see HardwareRunConfig
};

// What the link saw, for summary.json.
struct LinkStats {
  std::uint64_t received = 0;        // sensor packets used
  std::uint64_t stale = 0;           // an old or repeated sequence or robot time, skipped
  std::uint64_t undecodable = 0;     // failed to decode, skipped
  hardware::DecodeStatus last_error = hardware::DecodeStatus::Ok;
  std::uint64_t sent = 0;            // command packets
  std::uint64_t unacknowledged = 0;  // sensor packets acknowledging an older command than the last sent, skipped
  std::uint64_t resent = 0;          // commands sent again after resend_periods without an answer
  std::uint64_t send_failures = 0;   // datagrams (hello, command, goodbye) the socket refused
  int last_send_errno = 0;           // errno of the last refused one
  double time_origin = 0.0;          // s, robot clock of the session's first sensor packet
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
  // Tells the robot the run is over (it goes to its safe state): kGoodbyes
  // datagrams a control period apart, so one lost datagram does not leave the
  // robot waiting for its watchdog. Best effort, once per connection; the
  // destructor says it if nobody did (a run ended by an exception still lets
  // the robot go).
  void goodbye();
  static constexpr int kGoodbyes = 3;  // chosen: a loss of 3 in a row is a dead link, left to the robot's watchdog
  ~HardwareLink() override;

  const LinkStats& stats() const { return stats_; }
  SensorData makeSensorData() const;
  std::uint16_t localPort() const { return link_.localPort(); }

 private:
  // Waits up to `timeout` for a decodable sensor packet newer than the last
  // (and, once a command was sent, acknowledging it); false on timeout.
  bool receiveNext(SensorData& sensors, double timeout);
  // The first `bytes` of out_ to the robot; a refusal is counted with its errno.
  bool send(std::size_t bytes);
  std::string robotName() const;
  // What else went wrong, for a LinkLost message: undecodable packets since
  // `undecodable_before`, and refused sends.
  std::string trouble(const LinkStats& before) const;  // why a read found nothing usable, since `before`

  HardwareLinkParams params_;
  hardware::PacketShape shape_;
  hardware::UdpLink link_;
  std::vector<std::uint8_t> in_, out_;
  std::uint32_t last_sequence_ = 0;
  double last_time_ = 0.0;  // s, robot clock of the last packet used
  bool have_sequence_ = false;
  std::uint32_t command_sequence_ = 0;
  std::size_t command_bytes_ = 0;  // of the last command in out_ (0: none yet), resent as is
  JointCommand idle_command_;  // the hello's payload: zeros, never applied
  SensorData pending_;         // connect()'s first packet, returned by the first read()
  bool has_pending_ = false;
  bool connected_ = false;  // connect() succeeded and no goodbye since
  LinkStats stats_;
};

}  // namespace pab::runner
