// {{BANNER}}
//
// The synchronous automaton of application '{{APP}}': one call of react() is one
// instant. Inputs and outputs follow the interface of docs/trace-format.md:
//   inputs   STOP, VAL_<condition> (presence and value), DONE_<exec>
//   outputs  START_<exec>, KILL_<exec> (apply kills before starts), ERROR, terminated
// Static, allocation-free, no exceptions, no recursion, no loops: the reaction is
// straight-line code over the state the caller owns.
#ifndef {{GUARD}}
#define {{GUARD}}

#include <cstdint>

namespace {{NAMESPACE}} {

/// Exec instances (asynchronous calls), in the order of the arrays below.
enum class Exec : std::uint16_t {
{{EXEC_ENUM}}
};
inline constexpr std::uint16_t kExecCount = {{EXEC_COUNT}};
/// Conditions (boolean-valued inputs VAL_<name>).
enum class Condition : std::uint16_t {
{{CONDITION_ENUM}}
};
inline constexpr std::uint16_t kConditionCount = {{CONDITION_COUNT}};
/// The array index of an exec instance or a condition (the arrays of Inputs,
/// Outputs and State are indexed by them).
constexpr std::uint16_t index_of(Exec x) noexcept { return static_cast<std::uint16_t>(x); }
constexpr std::uint16_t index_of(Condition c) noexcept { return static_cast<std::uint16_t>(c); }
{{STATE_SIZE}}

/// Exec instance names ("RAmoveToLH", "RAmoveToLH_2" ...), by Exec.
extern const char* const kExecNames[{{EXEC_ARRAY}}];
/// The procedure each exec instance calls, by Exec.
extern const char* const kExecProcedures[{{EXEC_ARRAY}}];
/// Condition names, by Condition.
extern const char* const kConditionNames[{{CONDITION_ARRAY}}];

struct Inputs {
  bool stop;                                   ///< the operator's STOP
  bool value_present[{{CONDITION_ARRAY}}];     ///< VAL_c: a new value arrives
  bool value[{{CONDITION_ARRAY}}];             ///< its value
  bool done[{{EXEC_ARRAY}}];                   ///< DONE_x: exec x reports termination
};

struct Outputs {
  bool start[{{EXEC_ARRAY}}];  ///< START_x
  bool kill[{{EXEC_ARRAY}}];   ///< KILL_x (when both, kill the old call first)
  bool error;                  ///< ERROR: fatal error (report §3.6.4)
  bool terminated;             ///< the application has ended in this instant
};

/// Control state and condition values; owned by the caller (no globals).
struct State {
{{STATE_FIELDS}}
  bool value[{{CONDITION_ARRAY}}];
};

/// Puts `state` in the initial state (before the first instant).
void reset(State& state);
/// Runs one instant.
void react(State& state, const Inputs& in, Outputs& out);

}  // namespace {{NAMESPACE}}

#endif  // {{GUARD}}
