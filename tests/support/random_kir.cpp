//===- random_kir.cpp - Random kernel programs ----------------------------===//
#include "random_kir.hpp"

#include <string>

namespace rtgen::testing {
namespace {

class Generator {
public:
  Generator(std::uint32_t seed, const KirShape& shape) : rng_(seed), shape_(shape) {}

  KirProgram run() {
    program_.name = "random_kir";
    for (int i = 0; i < shape_.inputs; ++i) {
      inputs_.push_back(program_.add_signal("I" + std::to_string(i), SignalKind::Input));
    }
    output_ = program_.add_signal("O", SignalKind::Output);
    KirCondition condition;
    condition.name = "c";
    condition.presence = program_.add_signal("VAL_c", SignalKind::Input);
    program_.conditions.push_back(condition);
    program_.body = statement(shape_.max_depth);
    return std::move(program_);
  }

private:
  int pick(int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng_); }
  bool chance(double p) { return std::bernoulli_distribution(p)(rng_); }

  // Preemptions mostly on inputs: local signals make causality cycles likely.
  SignalId preempting_signal() {
    if (!locals_.empty() && chance(0.2)) return locals_[static_cast<std::size_t>(pick(static_cast<int>(locals_.size())))];
    return inputs_[static_cast<std::size_t>(pick(static_cast<int>(inputs_.size())))];
  }
  SignalId tested_signal() {
    if (!locals_.empty() && chance(0.5)) return locals_[static_cast<std::size_t>(pick(static_cast<int>(locals_.size())))];
    return inputs_[static_cast<std::size_t>(pick(static_cast<int>(inputs_.size())))];
  }

  KirNodePtr exec() {
    KirExec x;
    x.instance = "x" + std::to_string(program_.execs.size());
    x.procedure = x.instance;
    program_.execs.push_back(x);
    return kir::exec(static_cast<ExecId>(program_.execs.size() - 1));
  }

  KirNodePtr leaf() {
    switch (pick(7)) {
      case 0: return kir::nothing();
      case 1: return kir::pause();
      case 2:
        if (!locals_.empty() && chance(0.6)) return kir::emit(locals_.back());
        return kir::emit(output_);
      case 3:
        if (!traps_.empty()) return kir::exit(traps_[static_cast<std::size_t>(pick(static_cast<int>(traps_.size())))]);
        return kir::pause();
      default: return exec();
    }
  }

  KirNodePtr statement(int depth) {
    if (depth <= 0 || chance(0.15)) return leaf();
    const int d = depth - 1;
    switch (pick(12)) {
      case 0: return kir::seq(statement(d), statement(d));
      case 1: return kir::par(statement(d), statement(d));
      case 2: {
        const SignalId s = tested_signal();
        KirNodePtr then_part = statement(d);
        return kir::present(s, std::move(then_part), statement(d));
      }
      case 3: {
        KirNodePtr then_part = statement(d);
        return kir::if_value(0, chance(0.5), std::move(then_part), statement(d));
      }
      case 4: return kir::suspend(preempting_signal(), statement(d));
      case 5:
      case 6: {
        const SignalId s = preempting_signal();
        return kir::abort(s, statement(d), chance(0.4), chance(0.5));
      }
      case 7:
      case 8: {
        const TrapId t = program_.add_trap("T");
        traps_.push_back(t);
        KirNodePtr body = statement(d);
        traps_.pop_back();
        return kir::trap(t, std::move(body));
      }
      case 9: return kir::loop(kir::seq(statement(d), kir::pause()));
      case 10: {
        const SignalId s = program_.add_signal("S", SignalKind::Local);
        locals_.push_back(s);
        KirNodePtr body = statement(d);
        locals_.pop_back();
        return kir::signal(s, std::move(body));
      }
      default: return exec();
    }
  }

  std::mt19937 rng_;
  KirShape shape_;
  KirProgram program_;
  std::vector<SignalId> inputs_;
  SignalId output_ = kNoId;
  std::vector<SignalId> locals_;
  std::vector<TrapId> traps_;
};

}  // namespace

KirProgram random_kir(std::uint32_t seed, const KirShape& shape) { return Generator(seed, shape).run(); }

std::vector<InstantInput> random_kir_trace(const KirProgram& program, std::mt19937& rng, std::size_t length) {
  std::bernoulli_distribution present(0.3);
  std::bernoulli_distribution value(0.2);
  std::bernoulli_distribution done(0.35);
  std::bernoulli_distribution coin(0.5);
  std::vector<InstantInput> trace;
  for (std::size_t i = 0; i < length; ++i) {
    InstantInput in = InstantInput::empty_for(program);
    for (const SignalId s : program.input_signals()) in.signal_present[s] = present(rng) ? 1 : 0;
    for (std::size_t c = 0; c < program.conditions.size(); ++c) {
      const auto id = static_cast<ConditionId>(c);
      in.signal_present[program.conditions[c].presence] = 0;
      if (value(rng)) in.set_value(program, id, coin(rng));
    }
    for (std::size_t x = 0; x < program.execs.size(); ++x) in.done[x] = done(rng) ? 1 : 0;
    trace.push_back(std::move(in));
  }
  return trace;
}

}  // namespace rtgen::testing
