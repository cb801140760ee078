//===- trace_io.cpp - Reading input traces, writing output traces ---------===//
#include "rtgen/ir/trace_io.hpp"

#include <optional>
#include <string>
#include <vector>

namespace rtgen {
namespace {

struct Word {
  std::string text;
  std::uint32_t column;  // 1-based
};

bool split_json_array(std::string_view line, std::vector<Word>& words, std::uint32_t& bad_column) {
  std::size_t i = 1;  // after '['
  const auto skip = [&] {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == ',')) ++i;
  };
  skip();
  while (i < line.size() && line[i] != ']') {
    if (line[i] != '"') {
      bad_column = static_cast<std::uint32_t>(i + 1);
      return false;
    }
    const std::size_t close = line.find('"', i + 1);
    if (close == std::string_view::npos) {
      bad_column = static_cast<std::uint32_t>(i + 1);
      return false;
    }
    words.push_back({std::string(line.substr(i + 1, close - i - 1)), static_cast<std::uint32_t>(i + 2)});
    i = close + 1;
    skip();
  }
  if (i >= line.size()) {
    bad_column = static_cast<std::uint32_t>(line.size() + 1);
    return false;
  }
  return true;
}

void split_words(std::string_view line, std::vector<Word>& words) {
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
    const std::size_t begin = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t') ++i;
    if (i > begin) words.push_back({std::string(line.substr(begin, i - begin)), static_cast<std::uint32_t>(begin + 1)});
  }
}

// Why a word of a trace line is not an input: a message and, for a misspelt
// name, the closest name there is.
struct WordProblem {
  std::string message;
  std::string did_you_mean;
};

std::vector<std::string> exec_instance_names(const KirProgram& program) {
  std::vector<std::string> names;
  for (const KirExec& exec : program.execs) names.push_back(exec.instance);
  return names;
}

std::vector<std::string> condition_names(const KirProgram& program) {
  std::vector<std::string> names;
  for (const KirCondition& condition : program.conditions) names.push_back(condition.name);
  return names;
}

// Every word an input line may hold, for "did you mean" on a word of no kind.
std::vector<std::string> input_word_names(const KirProgram& program) {
  std::vector<std::string> names;
  for (SignalId s : program.input_signals()) {
    bool is_presence = false;
    for (const KirCondition& c : program.conditions) is_presence = is_presence || c.presence == s;
    if (!is_presence) names.push_back(program.signals[s].name);
  }
  for (const std::string& c : condition_names(program)) names.push_back("VAL_" + c + "=1");
  for (const std::string& x : exec_instance_names(program)) names.push_back("DONE_" + x);
  return names;
}

std::optional<WordProblem> apply_done(const KirProgram& program, const std::string& name, InstantInput& input) {
  const ExecId x = program.find_exec(name);
  if (x == kNoId) {
    return WordProblem{"unknown exec instance '" + name + "' in 'DONE_" + name + "'",
                       closest_name(name, exec_instance_names(program))};
  }
  input.done[x] = 1;
  return std::nullopt;
}

std::optional<WordProblem> apply_value(const KirProgram& program, const std::string& word, InstantInput& input) {
  const std::size_t eq = word.find('=');
  const std::string name = word.substr(4, eq == std::string::npos ? std::string::npos : eq - 4);
  const ConditionId c = program.find_condition(name);
  if (c == kNoId) {
    return WordProblem{"unknown condition '" + name + "' in '" + word + "'", closest_name(name, condition_names(program))};
  }
  if (eq == std::string::npos) return WordProblem{"'" + word + "' needs a value: VAL_" + name + "=0 or =1", ""};
  const std::string value = word.substr(eq + 1);
  if (value != "0" && value != "1") {
    return WordProblem{"bad value '" + value + "' for condition '" + name + "' (a condition's value is 0 or 1)", ""};
  }
  input.set_value(program, c, value == "1");
  return std::nullopt;
}

std::optional<WordProblem> apply_word(const KirProgram& program, const std::string& word, InstantInput& input) {
  if (word.rfind("DONE_", 0) == 0) return apply_done(program, word.substr(5), input);
  if (word.rfind("VAL_", 0) == 0) return apply_value(program, word, input);
  const SignalId s = program.find_interface_signal(word);
  if (s == kNoId || program.signals[s].kind != SignalKind::Input) {
    return WordProblem{"unknown input '" + word + "' (inputs: STOP, VAL_<condition>=0|1, DONE_<exec instance>)",
                       closest_name(word, input_word_names(program))};
  }
  input.signal_present[s] = 1;
  return std::nullopt;
}

std::string json_list(const std::vector<std::string>& items) {
  std::string out = "[";
  for (std::size_t i = 0; i < items.size(); ++i) out += (i ? ",\"" : "\"") + items[i] + "\"";
  return out + "]";
}

}  // namespace

std::optional<std::vector<TraceInstant>> read_trace(const KirProgram& program, const SourceManager& sources,
                                                    FileId file, DiagEngine& diags) {
  std::vector<TraceInstant> trace;
  const std::string_view text = sources.text(file);
  std::uint32_t line_number = 1;
  bool ok = true;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(start, end - start);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    TraceInstant instant;
    instant.input = InstantInput::empty_for(program);
    std::vector<Word> words;
    std::uint32_t bad_column = 0;
    if (!line.empty() && line.front() == '[') {
      if (!split_json_array(line, words, bad_column)) {
        const SourceLoc loc = sources.loc_at_line_col(file, line_number, bad_column);
        diags.error("trace", {loc, loc}, "malformed JSON array of input names");
        ok = false;
      }
    } else {
      split_words(line, words);
    }
    for (const Word& word : words) {
      const std::optional<WordProblem> problem = apply_word(program, word.text, instant.input);
      if (!problem) {
        instant.words.push_back(word.text);
        continue;
      }
      const SourceLoc begin = sources.loc_at_line_col(file, line_number, word.column);
      const SourceLoc stop = sources.loc_at(file, begin.offset + static_cast<std::uint32_t>(word.text.size()));
      Diagnostic& diag = diags.error("trace", {begin, stop}, problem->message);
      if (!problem->did_you_mean.empty()) diag.notes.push_back({{begin, stop}, "did you mean '" + problem->did_you_mean + "'?"});
      ok = false;
    }
    trace.push_back(std::move(instant));
    start = end + 1;
    ++line_number;
  }
  if (!ok) return std::nullopt;
  return trace;
}

std::vector<std::string> input_words(const KirProgram& program, const InstantInput& input) {
  std::vector<std::string> words;
  for (SignalId s : program.input_signals()) {
    bool is_presence = false;
    for (const KirCondition& c : program.conditions) is_presence = is_presence || c.presence == s;
    if (!is_presence && input.signal_present[s]) words.push_back(program.signals[s].name);
  }
  for (std::size_t c = 0; c < program.conditions.size(); ++c) {
    if (input.value_present[c]) words.push_back("VAL_" + program.conditions[c].name + "=" + (input.value[c] ? "1" : "0"));
  }
  for (std::size_t x = 0; x < program.execs.size(); ++x) {
    if (input.done[x]) words.push_back("DONE_" + program.execs[x].instance);
  }
  return words;
}

std::string format_instant_json(const KirProgram& program, std::size_t instant, const TraceInstant& in,
                                const InstantOutput& out) {
  std::vector<std::string> started;
  std::vector<std::string> killed;
  std::vector<std::string> emitted;
  for (std::size_t x = 0; x < program.execs.size(); ++x) {
    if (out.started[x]) started.push_back(program.execs[x].instance);
    if (out.killed[x]) killed.push_back(program.execs[x].instance);
  }
  for (std::size_t s = 0; s < program.signals.size(); ++s) {
    if (program.signals[s].kind == SignalKind::Output && out.emitted[s]) emitted.push_back(program.signals[s].name);
  }
  return "{\"instant\":" + std::to_string(instant) + ",\"inputs\":" + json_list(in.words) + ",\"started\":" +
         json_list(started) + ",\"killed\":" + json_list(killed) + ",\"emitted\":" + json_list(emitted) +
         ",\"terminated\":" + (out.terminated ? "true" : "false") + "}";
}

}  // namespace rtgen
