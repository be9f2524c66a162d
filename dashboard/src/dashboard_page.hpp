#pragma once
// The dashboard's one page (dashboard_page.html: HTML, plain JS and inline SVG, no network
// fetches but the dashboard's own endpoints), embedded in the binary at build time.

#include <string_view>

namespace bikeofc::dashboard {

std::string_view dashboard_page();

}  // namespace bikeofc::dashboard
