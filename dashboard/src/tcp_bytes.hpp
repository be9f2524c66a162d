#pragma once
// The kernel's count of bytes received on a TCP socket (TCP_INFO's tcpi_bytes_received,
// Linux 4.1 and later). Its own file: the count is in linux/tcp.h's struct tcp_info only,
// and linux/tcp.h cannot be included beside glibc's netinet/tcp.h (httplib.h includes that).

#include <cstdint>

namespace bikeofc::dashboard {

/// Bytes received on socket `fd` so far; 0 if the kernel does not say.
std::uint64_t tcp_bytes_received(int fd);

}  // namespace bikeofc::dashboard
