#pragma once
// Drives the dashboard's page in headless Chromium as a user would: a proxy in front of a
// dashboard serves its page with a probe script appended (same origin, so the probe reaches
// the page's DOM and functions) and passes every other request through. The probe clicks,
// types and measures what Chromium laid out, and writes its findings as JSON into
// <pre id="probe">, which --dump-dom brings back to the test.

#include <nlohmann/json.hpp>
#include <string>
#include <thread>

#include "runner_harness.hpp"

// After Eigen (through runner_harness.hpp): httplib.h brings <resolv.h>, whose `_res`
// macro breaks Eigen's parameters of that name.
#include <httplib.h>

class PageProbe {
 public:
  /// A proxy on a free loopback port in front of the dashboard on `dashboard_port`, whose
  /// page gets `probe` (JavaScript, run after the page's script) appended.
  PageProbe(int dashboard_port, std::string probe)
      : dashboard_port_(dashboard_port), probe_(std::move(probe)) {
    server_.Get(".*", [this](const httplib::Request& request, httplib::Response& response) {
      httplib::Client dashboard("127.0.0.1", dashboard_port_);
      dashboard.set_read_timeout(30);
      const auto answer = dashboard.Get(request.target.c_str());
      if (!answer) {
        response.status = 502;
        return;
      }
      std::string body = answer->body;
      if (request.path == "/") {
        const auto end = body.rfind("</body>");
        body.insert(end, "<pre id=\"probe\"></pre><script>\n" + probe_ + "\n</script>\n");
      }
      response.status = answer->status;
      for (const char* name : {"Content-Disposition", "Cache-Control"})
        if (answer->has_header(name)) response.set_header(name, answer->get_header_value(name));
      response.set_content(body, answer->get_header_value("Content-Type").c_str());
    });
    port_ = server_.bind_to_any_port("127.0.0.1");
    thread_ = std::thread([this] { server_.listen_after_bind(); });
  }
  ~PageProbe() {
    server_.stop();
    thread_.join();
  }
  PageProbe(const PageProbe&) = delete;
  PageProbe& operator=(const PageProbe&) = delete;

  std::string url(const std::string& fragment = "") const {
    return "http://127.0.0.1:" + std::to_string(port_) + "/" + fragment;
  }

  /// Loads the page at `fragment` in a `width` x `height` window for `budget_ms` of virtual
  /// time; the probe's JSON (null when it wrote none: the DOM is in the harness's log).
  nlohmann::json run(bikeofc::testing::RunnerHarness& harness, const std::string& fragment,
                     const std::string& log_name, int width = 1400, int height = 1000,
                     int budget_ms = 5000) {
    auto& browser = harness.start_child(
        {BIKEOFC_TEST_CHROMIUM, "--headless", "--no-sandbox", "--disable-gpu", "--hide-scrollbars",
         "--user-data-dir=" + harness.file("chromium-profile-" + log_name).string(),
         "--window-size=" + std::to_string(width) + "," + std::to_string(height),
         "--virtual-time-budget=" + std::to_string(budget_ms), "--dump-dom", url(fragment)},
        log_name);
    browser.wait_for(std::chrono::seconds(60));
    const std::string dom = harness.read_log(log_name);
    // Not std::regex: its recursion overflows the stack on a PNG's base64 text.
    const std::string open = "<pre id=\"probe\">";
    const auto start = dom.find(open);
    const auto end = start == std::string::npos ? start : dom.find("</pre>", start);
    if (end == std::string::npos || end == start + open.size()) return nullptr;
    std::string text = dom.substr(start + open.size(), end - start - open.size());
    // --dump-dom escapes the text of an element.
    for (const auto& [entity, character] : std::initializer_list<std::pair<std::string, char>>{
             {"&quot;", '"'}, {"&lt;", '<'}, {"&gt;", '>'}, {"&amp;", '&'}}) {
      for (std::size_t at = text.find(entity); at != std::string::npos;
           at = text.find(entity, at + 1))
        text.replace(at, entity.size(), 1, character);
    }
    return nlohmann::json::parse(text);
  }

 private:
  int dashboard_port_;
  std::string probe_;
  httplib::Server server_;
  int port_ = 0;
  std::thread thread_;
};

/// The probe's frame: `body` runs once the page has drawn after its first poll (with `await`
/// available), and what it returns is written into <pre id="probe">.
inline std::string probe_script(const std::string& body) {
  return R"js(
(async () => {
  const settle = () => new Promise(resolve => setTimeout(resolve, 50));
  while (!(Number(document.body.dataset.updates) >= 1)) await settle();
  let result;
  try {
    result = await (async () => {)js" +
         body + R"js(
    })();
  } catch (error) {
    result = {probe_error: String(error && error.stack || error)};
  }
  document.getElementById("probe").textContent = JSON.stringify(result);
})();
)js";
}
