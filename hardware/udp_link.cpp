#include "hardware/udp_link.hpp"

#include <arpa/inet.h>
#include <netdb.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>

namespace pab::hardware {
namespace {

std::string errnoText(int error) { return std::strerror(error); }

in_addr resolveAddress(const std::string& host) {
  addrinfo hints{};
  hints.ai_family = AF_INET;
  hints.ai_socktype = SOCK_DGRAM;
  addrinfo* found = nullptr;
  const int rc = ::getaddrinfo(host.c_str(), nullptr, &hints, &found);
  if (rc != 0) {
    const std::string reason = rc == EAI_SYSTEM ? errnoText(errno) : ::gai_strerror(rc);
    throw LinkError("cannot resolve peer host '" + host + "': " + reason);
  }
  sockaddr_in address{};
  std::memcpy(&address, found->ai_addr, sizeof(address));
  ::freeaddrinfo(found);
  return address.sin_addr;
}

sockaddr_in resolve(const Endpoint& endpoint) {
  if (endpoint.port == 0)
    throw LinkError("peer " + endpoint.host + ":0: port 0 is not a destination");
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr = resolveAddress(endpoint.host);
  address.sin_port = htons(endpoint.port);
  return address;
}

bool sameAddress(const sockaddr_in& a, const sockaddr_in& b) {
  return a.sin_addr.s_addr == b.sin_addr.s_addr && a.sin_port == b.sin_port;
}

bool wouldBlock(int error) { return error == EAGAIN || error == EWOULDBLOCK; }

// Waits until the socket is readable or `remaining` runs out; false on timeout.
bool waitReadable(int socket, std::chrono::nanoseconds remaining) {
  const auto seconds = std::chrono::duration_cast<std::chrono::seconds>(remaining);
  const timespec wait{static_cast<time_t>(seconds.count()), static_cast<long>((remaining - seconds).count())};
  pollfd descriptor{socket, POLLIN, 0};
  const int rc = ::ppoll(&descriptor, 1, &wait, nullptr);
  if (rc < 0 && errno != EINTR) throw LinkError("UDP poll: " + errnoText(errno));
  return rc > 0;  // EINTR: the caller recomputes the remaining time and polls again
}

}  // namespace

void resolveHost(const std::string& host) { (void)resolveAddress(host); }

UdpLink::UdpLink(std::uint16_t local_port, std::optional<Endpoint> peer) {
  if (peer) {
    peer_ = resolve(*peer);  // before the socket, so a bad name leaks nothing
    fixed_peer_ = has_peer_ = true;
  }
  socket_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  if (socket_ < 0) throw LinkError("cannot open a UDP socket: " + errnoText(errno));
  sockaddr_in local{};
  local.sin_family = AF_INET;
  local.sin_addr.s_addr = htonl(INADDR_ANY);
  local.sin_port = htons(local_port);
  if (::bind(socket_, reinterpret_cast<const sockaddr*>(&local), sizeof(local)) != 0) {
    const int error = errno;
    ::close(socket_);
    throw BindError("cannot bind UDP port " + std::to_string(local_port) + ": " + errnoText(error));
  }
  socklen_t length = sizeof(local);
  if (::getsockname(socket_, reinterpret_cast<sockaddr*>(&local), &length) != 0) {
    const int error = errno;
    ::close(socket_);
    throw LinkError("UDP port " + std::to_string(local_port) + ": getsockname: " + errnoText(error));
  }
  local_port_ = ntohs(local.sin_port);
}

UdpLink::~UdpLink() {
  if (socket_ >= 0) ::close(socket_);
}

bool UdpLink::send(std::span<const std::uint8_t> datagram) {
  if (!has_peer_) return false;
  for (;;) {
    const ssize_t sent = ::sendto(socket_, datagram.data(), datagram.size(), MSG_DONTWAIT,
                                  reinterpret_cast<const sockaddr*>(&peer_), sizeof(peer_));
    if (sent >= 0) return static_cast<std::size_t>(sent) == datagram.size();
    if (errno != EINTR) return false;
  }
}

std::size_t UdpLink::receive(std::span<std::uint8_t> buffer, double timeout) {
  using Clock = std::chrono::steady_clock;
  const auto budget = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(
      timeout > 0.0 ? timeout : 0.0));
  const Clock::time_point deadline = Clock::now() + budget;
  for (;;) {
    sockaddr_in sender{};
    socklen_t sender_length = sizeof(sender);
    const ssize_t length = ::recvfrom(socket_, buffer.data(), buffer.size(), MSG_DONTWAIT | MSG_TRUNC,
                                      reinterpret_cast<sockaddr*>(&sender), &sender_length);
    if (length > 0) {
      if (!fixed_peer_) {
        peer_ = sender;
        has_peer_ = true;
        return static_cast<std::size_t>(length);
      }
      if (sameAddress(sender, peer_)) return static_cast<std::size_t>(length);
      continue;  // a stranger's datagram: discarded, look at the next one
    }
    if (length == 0) continue;  // empty datagram: not a packet, and 0 means timeout
    if (errno == EINTR) continue;
    if (!wouldBlock(errno)) throw LinkError("UDP port " + std::to_string(local_port_) + ": receive: " +
                                            errnoText(errno));
    const auto remaining = deadline - Clock::now();
    if (remaining <= Clock::duration::zero()) return 0;
    if (!waitReadable(socket_, remaining) && Clock::now() >= deadline) return 0;
  }
}

int UdpLink::drain() {
  int discarded = 0;
  std::uint8_t byte = 0;
  for (;;) {
    const ssize_t length = ::recv(socket_, &byte, sizeof(byte), MSG_DONTWAIT | MSG_TRUNC);
    if (length >= 0) {
      ++discarded;
      continue;
    }
    if (errno == EINTR) continue;
    if (wouldBlock(errno)) return discarded;
    throw LinkError("UDP port " + std::to_string(local_port_) + ": drain: " + errnoText(errno));
  }
}

}  // namespace pab::hardware
