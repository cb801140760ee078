//===- trace_io.hpp - Reading input traces, writing output traces -*- C++ -*-===//
//
// An input trace gives the inputs of each instant, one line per instant, in
// either form (docs/trace-format.md):
//   reference-trace form:  DONE_T1 VAL_C=1 STOP          (an empty line: no input)
//   JSON form:             ["DONE_T1", "VAL_C=1", "STOP"]
// Names: STOP and other input signals, VAL_<condition>=0|1, DONE_<exec instance>.
// Unknown names are errors with file:line:col.
//
// The output of an instant is one JSON object per line:
//   {"instant":3,"inputs":["DONE_T1"],"started":["T2"],"killed":[],"emitted":[],"terminated":false}
//
//===----------------------------------------------------------------------===//
#ifndef RTGEN_IR_TRACE_IO_H_
#define RTGEN_IR_TRACE_IO_H_

#include <optional>
#include <string>
#include <vector>

#include "rtgen/ir/reaction.hpp"
#include "rtgen/support/diagnostics.hpp"

namespace rtgen {

struct TraceInstant {
  InstantInput input;
  std::vector<std::string> words;  ///< the input names as written
};

std::optional<std::vector<TraceInstant>> read_trace(const KirProgram& program, const SourceManager& sources,
                                                    FileId file, DiagEngine& diags);

std::string format_instant_json(const KirProgram& program, std::size_t instant, const TraceInstant& in,
                                const InstantOutput& out);

/// The inputs of an instant written back as words (for random traces).
std::vector<std::string> input_words(const KirProgram& program, const InstantInput& input);

}  // namespace rtgen

#endif  // RTGEN_IR_TRACE_IO_H_
