#pragma once
// Which requests the dashboard answers, decided from their headers before any body is read:
//   - DNS rebinding: a page of another site whose name was re-pointed at this host sends its
//     own name as Host. Allowed are IP literals (no name to rebind), localhost, this host's
//     name and the names given (--allow-host); anything else, or no Host, is refused.
//   - Cross-site requests (CSRF): a form of another site can POST here without a preflight
//     (text/plain needs none). A POST is refused when its Origin is not this dashboard's
//     (http://HOST), or, without an Origin, when the browser's Sec-Fetch-Site says another
//     site sent it. Clients that are not browsers (curl, scripts) send neither and pass.
//   - Size: a body over the limit, or one of unknown length (chunked), is refused unread.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace bikeofc::dashboard {

struct RequestHeaders {
  std::string method;
  std::optional<std::string> host;
  std::optional<std::string> origin;
  std::optional<std::string> fetch_site;  // Sec-Fetch-Site
  std::optional<std::string> content_length;
  bool chunked = false;  // a Transfer-Encoding header
};

struct Refusal {
  int status;
  std::string message;
};

/// This host's name (gethostname) and `extra`, lower-case: the names Host may carry.
std::vector<std::string> allowed_host_names(const std::vector<std::string>& extra);

/// Why the request is refused, or nothing when it may be answered.
std::optional<Refusal> refuse_request(const RequestHeaders& request,
                                      const std::vector<std::string>& host_names,
                                      std::size_t max_body_bytes);

}  // namespace bikeofc::dashboard
