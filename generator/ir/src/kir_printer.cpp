//===- kir_printer.cpp - Kernel IR as Esterel v5 text ---------------------===//
#include "rtgen/ir/kir_printer.hpp"

#include <set>
#include <vector>

namespace rtgen {
namespace {

// Esterel v5 keywords: a name that is one gets a trailing underscore.
bool is_esterel_keyword(const std::string& name) {
  static const std::set<std::string> keywords = {
      "abort", "and", "await", "call", "case", "combine", "constant", "copymodule", "do", "each", "else",
      "elsif", "emit", "end", "every", "exec", "exit", "false", "function", "halt", "handle", "if",
      "immediate", "in", "input", "inputoutput", "loop", "module", "not", "nothing", "or", "output",
      "pause", "positive", "pre", "present", "procedure", "relation", "repeat", "return", "run", "sensor",
      "signal", "suspend", "sustain", "task", "then", "tick", "timeout", "times", "trap", "true", "type",
      "upto", "var", "watching", "weak", "when", "with"};
  return keywords.count(name) != 0;
}

// One Esterel name per interface signal, condition value, return signal, task,
// local signal and trap, all different: interface names first (they are what the
// environment binds to), then locals and traps with their id appended (the IR
// names need not be unique, the Esterel text must not shadow). A name taken
// already gets underscores until it is free.
class EsterelNames {
public:
  explicit EsterelNames(const KirProgram& program) {
    signals_.resize(program.signals.size());
    std::vector<bool> presence(program.signals.size(), false);
    for (const KirCondition& c : program.conditions) {
      if (c.presence < presence.size() && program.signals[c.presence].kind == SignalKind::Input) presence[c.presence] = true;
    }
    for (std::size_t s = 0; s < program.signals.size(); ++s) {
      if (program.signals[s].kind != SignalKind::Local) signals_[s] = claim(esterel_identifier(program.signals[s].name));
    }
    for (const KirCondition& c : program.conditions) {
      values_.push_back(c.presence < presence.size() && presence[c.presence] ? signals_[c.presence]
                                                                             : claim("VAL_" + esterel_identifier(c.name)));
    }
    for (const KirExec& x : program.execs) {
      returns_.push_back(claim("DONE_" + esterel_identifier(x.instance)));
      tasks_.push_back(claim(esterel_identifier(x.instance)));
    }
    for (std::size_t s = 0; s < program.signals.size(); ++s) {
      if (program.signals[s].kind == SignalKind::Local) {
        signals_[s] = claim(esterel_identifier(program.signals[s].name) + "_" + std::to_string(s));
      }
    }
    for (std::size_t t = 0; t < program.traps.size(); ++t) {
      traps_.push_back(claim(esterel_identifier(program.traps[t].name) + "_" + std::to_string(t)));
    }
    presence_ = std::move(presence);
  }

  const std::string& signal(SignalId id) const { return signals_.at(id); }
  const std::string& trap(TrapId id) const { return traps_.at(id); }
  /// The valued input that carries condition c (its presence signal).
  const std::string& value(ConditionId id) const { return values_.at(id); }
  const std::string& done(ExecId id) const { return returns_.at(id); }
  const std::string& task(ExecId id) const { return tasks_.at(id); }
  /// A condition's presence signal is declared as its valued input, not as a pure one.
  bool is_condition_presence(SignalId id) const { return id < presence_.size() && presence_[id]; }

private:
  std::string claim(std::string name) {
    while (is_esterel_keyword(name) || taken_.count(name) != 0) name += "_";
    taken_.insert(name);
    return name;
  }

  std::set<std::string> taken_;
  std::vector<std::string> signals_;
  std::vector<std::string> traps_;
  std::vector<std::string> values_;
  std::vector<std::string> returns_;
  std::vector<std::string> tasks_;
  std::vector<bool> presence_;
};

class Printer {
public:
  Printer(const KirProgram& program, const EsterelNames& names, const KirPrintOptions& options)
      : program_(program), names_(names), options_(options) {}

  std::string run(const KirNode& node, int indent) {
    print(node, indent);
    return out_;
  }

private:
  const std::string& signal(SignalId id) const { return names_.signal(id); }
  const std::string& trap(TrapId id) const { return names_.trap(id); }

  void line(int indent, const std::string& text) {
    out_.append(static_cast<std::size_t>(indent) * 2, ' ');
    out_ += text;
    out_ += '\n';
  }

  void comment(const KirNode& node, int indent) {
    if (!options_.source_comments) return;
    if (node.note.empty() && !node.origin.begin.valid()) return;
    std::string text = "% ";
    if (node.origin.begin.valid()) {
      if (options_.sources != nullptr) text += options_.sources->path(node.origin.begin.file) + ":";
      text += std::to_string(node.origin.begin.line) + ":" + std::to_string(node.origin.begin.column);
      if (!node.note.empty()) text += " ";
    }
    text += node.note;
    for (char& c : text) {
      if (c == '%') c = ' ';
    }
    line(indent, "%" + text.substr(1) + " %");
  }

  void print(const KirNode& node, int indent) {
    comment(node, indent);
    switch (node.kind) {
      case KirKind::Nothing: line(indent, "nothing"); return;
      case KirKind::Pause: line(indent, "pause"); return;
      case KirKind::Emit: line(indent, "emit " + signal(node.signal)); return;
      case KirKind::Exit: line(indent, "exit " + trap(node.trap)); return;
      case KirKind::Exec: print_exec(node, indent); return;
      case KirKind::Present:
        line(indent, "present " + signal(node.signal) + " then");
        print(*node.children[0], indent + 1);
        line(indent, "else");
        print(*node.children[1], indent + 1);
        line(indent, "end present");
        return;
      case KirKind::IfValue:
        line(indent, std::string("if ") + (node.negated ? "not " : "") + "?" + names_.value(node.condition) + " then");
        print(*node.children[0], indent + 1);
        line(indent, "else");
        print(*node.children[1], indent + 1);
        line(indent, "end if");
        return;
      case KirKind::Suspend:
        line(indent, "suspend");
        print(*node.children[0], indent + 1);
        line(indent, "when " + signal(node.signal));
        return;
      case KirKind::Abort:
        line(indent, node.weak ? "weak abort" : "abort");
        print(*node.children[0], indent + 1);
        line(indent, std::string("when ") + (node.immediate ? "immediate " : "") + signal(node.signal));
        return;
      case KirKind::Trap:
        line(indent, "trap " + trap(node.trap) + " in");
        print(*node.children[0], indent + 1);
        line(indent, "end trap");
        return;
      case KirKind::Loop:
        line(indent, "loop");
        print(*node.children[0], indent + 1);
        line(indent, "end loop");
        return;
      case KirKind::Signal:
        line(indent, "signal " + signal(node.signal) + " in");
        print(*node.children[0], indent + 1);
        line(indent, "end signal");
        return;
      case KirKind::Seq:
      case KirKind::Par: print_list(node, indent); return;
    }
  }

  void print_list(const KirNode& node, int indent) {
    const bool par = node.kind == KirKind::Par;
    line(indent, "[");
    for (std::size_t i = 0; i < node.children.size(); ++i) {
      if (i > 0) line(indent, par ? "||" : ";");
      print(*node.children[i], indent + 1);
    }
    line(indent, "]");
  }

  void print_exec(const KirNode& node, int indent) {
    line(indent, "exec " + names_.task(node.exec) + "() () return " + names_.done(node.exec));
  }

  const KirProgram& program_;
  const EsterelNames& names_;
  const KirPrintOptions& options_;
  std::string out_;
};

}  // namespace

std::string esterel_identifier(const std::string& name) {
  std::string id = name;
  for (char& c : id) {
    if (c == '-' || c == '.') c = '_';
  }
  return id;
}

std::string print_kir(const KirProgram& program, const KirNode& node, const KirPrintOptions& options) {
  const EsterelNames names(program);
  return Printer(program, names, options).run(node, 0);
}

// Interface declarations, each name once: pure inputs, the valued input of each
// condition (VAL_c, read as `present VAL_c` and `?VAL_c`), the return signal of
// each task, outputs, tasks.
std::string print_kir_module(const KirProgram& program, const KirPrintOptions& options) {
  const EsterelNames names(program);
  std::string out = "% Generated by rtgen: the kernel Esterel translation of the plan (DO NOT EDIT) %\n";
  out += "module M_" + esterel_identifier(program.name) + " :\n";
  for (std::size_t s = 0; s < program.signals.size(); ++s) {
    const auto id = static_cast<SignalId>(s);
    if (program.signals[s].kind == SignalKind::Input && !names.is_condition_presence(id)) {
      out += "input " + names.signal(id) + ";\n";
    }
  }
  for (std::size_t c = 0; c < program.conditions.size(); ++c) {
    out += "input " + names.value(static_cast<ConditionId>(c)) + " : boolean;\n";
  }
  for (std::size_t x = 0; x < program.execs.size(); ++x) out += "return " + names.done(static_cast<ExecId>(x)) + ";\n";
  for (std::size_t s = 0; s < program.signals.size(); ++s) {
    if (program.signals[s].kind == SignalKind::Output) out += "output " + names.signal(static_cast<SignalId>(s)) + ";\n";
  }
  for (std::size_t x = 0; x < program.execs.size(); ++x) out += "task " + names.task(static_cast<ExecId>(x)) + " () ();\n";
  if (program.body) out += Printer(program, names, options).run(*program.body, 0);
  out += "end module\n";
  return out;
}

}  // namespace rtgen
