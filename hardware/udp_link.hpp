#pragma once
// One UDP socket carrying wire-format packets between PAB and a robot (or its
// bridge emulator). IPv4 only. Construction may allocate and throw; send,
// receive and drain do not allocate (they run inside the control tick).

#include <netinet/in.h>

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>

namespace pab::hardware {

struct LinkError : std::runtime_error {
  using std::runtime_error::runtime_error;
};
// The local port could not be bound (in use, or not ours to take).
struct BindError : LinkError {
  using LinkError::LinkError;
};

struct Endpoint {
  std::string host = "127.0.0.1";  // IPv4 literal or a resolvable name
  std::uint16_t port = 0;
};

// Resolves `host` (an IPv4 literal or a name) as UdpLink resolves its peer;
// throws LinkError with the resolver's reason if it names no IPv4 address.
void resolveHost(const std::string& host);

class UdpLink {
 public:
  // Binds UDP `local_port` on all interfaces (0: the OS picks one; localPort() says which).
  // With a peer, send() goes there; without (std::nullopt), send() answers the sender of the
  // last datagram received (the robot side, which waits for the controller to speak first).
  // Throws LinkError naming the host/port and strerror (unresolvable host, peer port 0,
  // ...); BindError if `local_port` cannot be bound (in use, ...).
  UdpLink(std::uint16_t local_port, std::optional<Endpoint> peer);
  ~UdpLink();  // closes the socket
  UdpLink(const UdpLink&) = delete;
  UdpLink& operator=(const UdpLink&) = delete;

  std::uint16_t localPort() const { return local_port_; }
  bool hasPeer() const { return has_peer_; }  // a fixed peer, or someone has spoken to us

  // One datagram to the peer; false if there is no peer yet or sendto failed
  // (a full send buffer included: it never blocks).
  bool send(std::span<const std::uint8_t> datagram);

  // Waits up to `timeout` seconds (0 or less: poll once) for one datagram, copies it into
  // `buffer`, and returns its full length (larger than buffer.size() if it was truncated),
  // or 0 on timeout. Datagrams from anyone but the fixed peer's address (IP and port) are
  // discarded and the wait goes on for the remaining time; so are empty datagrams, whose
  // length 0 would read as a timeout. Throws LinkError only on real socket errors (EINTR
  // is retried).
  std::size_t receive(std::span<std::uint8_t> buffer, double timeout);

  // Discards every datagram already queued, from anyone; returns how many.
  // Does not change who send() answers.
  int drain();

 private:
  int socket_ = -1;
  std::uint16_t local_port_ = 0;
  bool fixed_peer_ = false;
  bool has_peer_ = false;
  sockaddr_in peer_{};  // the fixed peer, or the last sender
};

}  // namespace pab::hardware
