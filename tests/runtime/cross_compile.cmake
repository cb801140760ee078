# CTest script: cross-compiles target_runtime, the generated cell43 automaton and
# the cell43 firmware unit for Cortex-M7 (-c, -O2, the embedded flags), prints the
# .text size of each object and the total (arm-none-eabi-size), and fails if an
# object needs the heap, exceptions or RTTI (undefined malloc / operator new /
# __cxa_throw / typeinfo ...). Then links them with MAIN into a complete image
# (newlib-nano, nosys, --gc-sections), prints its size, and fails if the image
# contains a heap allocator. Exit code 77 (skipped) when the toolchain is missing.
#   -DCXX= -DSIZE= -DNM=  tools;  -DSOURCES=a|b  -DINCLUDES=a|b  -DFLAGS=a|b
#   -DMAIN=file.cpp  -DOUT=dir
cmake_minimum_required(VERSION 3.25)
if(NOT CXX OR NOT SIZE OR NOT NM OR NOT EXISTS "${CXX}")
  message("arm-none-eabi toolchain not found: skipped")
  cmake_language(EXIT 77)
endif()
string(REPLACE "|" ";" sources "${SOURCES}")
string(REPLACE "|" ";" includes "${INCLUDES}")
string(REPLACE "|" ";" flags "${FLAGS}")
set(target_flags -std=c++17 -mcpu=cortex-m7 -mthumb -mfloat-abi=hard -mfpu=fpv5-d16 -O2
    -ffunction-sections -fdata-sections -fno-threadsafe-statics)
set(include_flags)
foreach(dir ${includes})
  list(APPEND include_flags -I${dir})
endforeach()
file(MAKE_DIRECTORY ${OUT})

set(objects)
foreach(source ${sources})
  get_filename_component(stem ${source} NAME_WE)
  set(object ${OUT}/${stem}.o)
  execute_process(COMMAND ${CXX} ${target_flags} ${flags} ${include_flags} -c ${source} -o ${object}
                  RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "cross-compiling ${source} failed:\n${err}")
  endif()
  list(APPEND objects ${object})
endforeach()

execute_process(COMMAND ${SIZE} -t ${objects} OUTPUT_VARIABLE sizes RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "arm-none-eabi-size failed")
endif()
message("Cortex-M7 (-O2 -mthumb -mfpu=fpv5-d16) object sizes:\n${sizes}")

# No object may reach for the heap or for exception support.
execute_process(COMMAND ${NM} -u ${objects} OUTPUT_VARIABLE undefined)
set(forbidden malloc calloc realloc free _Znwj _Znaj _ZdlPv _ZdaPv _ZdlPvj _ZdaPvj __cxa_allocate_exception
    __cxa_throw __cxa_begin_catch __cxa_rethrow __gxx_personality_v0 __dynamic_cast)
string(REPLACE "\n" ";" lines "${undefined}")
foreach(line ${lines})
  string(STRIP "${line}" line)
  string(REGEX REPLACE "^U[ \t]+" "" symbol "${line}")
  if(symbol IN_LIST forbidden OR symbol MATCHES "^_ZTI")
    message(FATAL_ERROR "a cross-compiled object references ${symbol} (heap, exceptions or RTTI):\n${undefined}")
  endif()
endforeach()
message("undefined symbols (none may be heap, exception or RTTI support):\n${undefined}")

# The complete image: no allocator may be linked in.
set(image ${OUT}/image.elf)
execute_process(COMMAND ${CXX} ${target_flags} ${flags} ${include_flags} --specs=nosys.specs --specs=nano.specs
                        -Wl,--gc-sections ${MAIN} ${objects} -o ${image}
                RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "linking the Cortex-M7 image failed:\n${err}")
endif()
execute_process(COMMAND ${SIZE} ${image} OUTPUT_VARIABLE image_size)
message("linked image (newlib-nano, --gc-sections):\n${image_size}")
execute_process(COMMAND ${NM} ${image} OUTPUT_VARIABLE image_symbols)
foreach(symbol malloc _malloc_r calloc realloc _Znwj _Znaj __cxa_allocate_exception)
  if(image_symbols MATCHES "[ \t][TtWw] ${symbol}\n")
    message(FATAL_ERROR "the linked image contains ${symbol}")
  endif()
endforeach()
