#pragma once
// A file's bytes as a string (empty when it cannot be read), for the tests that read what a
// command wrote.

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

inline std::string file_text(const std::filesystem::path& path) {
  std::ifstream file(path, std::ios::binary);
  std::ostringstream text;
  text << file.rdbuf();
  return text.str();
}
