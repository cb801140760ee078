//===- output_files.cpp - Writing generated sources -----------------------===//
#include "output_files.hpp"

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>

namespace rtgen {

std::string content_hash(const std::vector<std::string_view>& texts) {
  std::uint64_t hash = 1469598103934665603ull;
  for (std::string_view text : texts) {
    for (unsigned char c : text) {
      hash ^= c;
      hash *= 1099511628211ull;
    }
  }
  char digits[17];
  std::snprintf(digits, sizeof digits, "%016llx", static_cast<unsigned long long>(hash));
  return digits;
}

bool write_generated_files(const std::string& dir, const std::vector<GeneratedFile>& files, std::ostream& err) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(dir, ec);
  for (const GeneratedFile& file : files) {
    const fs::path path = fs::path(dir) / file.name;
    std::ofstream out(path, std::ios::binary);
    out << file.text;
    if (!out) {
      err << "rtgen: error: cannot write '" << path.string() << "'\n";
      return false;
    }
  }
  return true;
}

}  // namespace rtgen
