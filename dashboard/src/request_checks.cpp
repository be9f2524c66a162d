#include "request_checks.hpp"

#include <arpa/inet.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <climits>

namespace bikeofc::dashboard {
namespace {

std::string lower(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return text;
}

/// A Host header's name without its port ("[::1]:8470" -> "::1", "a.b:80" -> "a.b").
std::string host_name(const std::string& host) {
  if (host.starts_with("[")) {
    const auto end = host.find(']');
    return end == std::string::npos ? host : host.substr(1, end - 1);
  }
  const auto colon = host.find(':');
  return lower(colon == std::string::npos ? host : host.substr(0, colon));
}

bool ip_literal(const std::string& name) {
  unsigned char address[16];
  return inet_pton(AF_INET, name.c_str(), address) == 1 ||
         inet_pton(AF_INET6, name.c_str(), address) == 1;
}

std::string joined(const std::vector<std::string>& names) {
  std::string text;
  for (const auto& name : names) text += (text.empty() ? "" : ", ") + name;
  return text;
}

}  // namespace

std::vector<std::string> allowed_host_names(const std::vector<std::string>& extra) {
  std::vector<std::string> names{"localhost"};
  char name[HOST_NAME_MAX + 1] = {};
  if (gethostname(name, sizeof name - 1) == 0 && name[0] != '\0') names.push_back(lower(name));
  for (const auto& e : extra) names.push_back(lower(e));
  return names;
}

std::optional<Refusal> refuse_request(const RequestHeaders& request,
                                      const std::vector<std::string>& host_names,
                                      std::size_t max_body_bytes) {
  if (!request.host || request.host->empty())
    return Refusal{400, "a request without a Host header is refused"};
  const std::string name = host_name(*request.host);
  if (!ip_literal(name) &&
      std::find(host_names.begin(), host_names.end(), name) == host_names.end()) {
    return Refusal{403, "Host " + *request.host +
                            " is not a name of this dashboard (refused against DNS rebinding); "
                            "allowed: IP addresses, " +
                            joined(host_names) +
                            "; `bikeofc dashboard --allow-host NAME` adds one"};
  }
  if (request.chunked) return Refusal{411, "a body of unknown length (chunked) is refused"};
  if (request.content_length) {
    const std::string& length = *request.content_length;
    const bool digits = !length.empty() && length.size() <= 18 &&
                        std::all_of(length.begin(), length.end(),
                                    [](unsigned char c) { return std::isdigit(c) != 0; });
    if (!digits || std::stoull(length) > max_body_bytes) {
      return Refusal{413, "a request body over " + std::to_string(max_body_bytes) +
                              " bytes is refused (Content-Length " + length + ")"};
    }
  }
  if (request.method == "GET" || request.method == "HEAD") return std::nullopt;
  if (request.origin) {
    if (lower(*request.origin) != "http://" + lower(*request.host)) {
      return Refusal{403, "cross-site request refused: Origin " + *request.origin +
                              " is not this dashboard (http://" + *request.host + ")"};
    }
  } else if (request.fetch_site && *request.fetch_site != "same-origin" &&
             *request.fetch_site != "none") {
    return Refusal{403, "cross-site request refused (Sec-Fetch-Site: " + *request.fetch_site + ")"};
  }
  return std::nullopt;
}

}  // namespace bikeofc::dashboard
