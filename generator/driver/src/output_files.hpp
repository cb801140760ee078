//===- output_files.hpp - Writing generated sources -----------*- C++ -*-===//
//
// What `build` and `model` share: the hash their banners quote, so a generated
// file names the exact inputs it was made from, and writing a set of files into
// an output folder with an error message instead of a silent failure.
//
//===----------------------------------------------------------------------===//
#ifndef RTGEN_DRIVER_OUTPUT_FILES_H_
#define RTGEN_DRIVER_OUTPUT_FILES_H_

#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include "rtgen/backend/netlist_to_cpp.hpp"

namespace rtgen {

/// FNV-1a of `texts` in order, as 16 hex digits.
std::string content_hash(const std::vector<std::string_view>& texts);

/// Creates `dir` and writes every file into it; false (and `rtgen: error: ...` on
/// `err`) when one cannot be written.
bool write_generated_files(const std::string& dir, const std::vector<GeneratedFile>& files, std::ostream& err);

}  // namespace rtgen

#endif  // RTGEN_DRIVER_OUTPUT_FILES_H_
