# Warning sets. The generator is ordinary C++20; emitted code and target_runtime
# follow the embedded rules of docs/design-rules.md and get the stricter set.
set(RTGEN_GENERATOR_WARNINGS -Wall -Wextra -Wpedantic)
set(RTGEN_EMBEDDED_FLAGS -Wall -Wextra -Wpedantic -Wconversion -Werror -fno-exceptions -fno-rtti)
