#pragma once
// Whether the headless Chromium the browser and page tests drive is installed
// (BIKEOFC_TEST_CHROMIUM, found by tests/dashboard/CMakeLists.txt; scripts/setup installs it).

#include <unistd.h>

#include <string>

inline bool have_chromium() {
  const std::string chromium = BIKEOFC_TEST_CHROMIUM;
  return !chromium.empty() && access(chromium.c_str(), X_OK) == 0;
}
