# Which of the three targets this configure is for, and the per-target helpers.
#   TANDEM_TARGET = host | avr | arm
if(CMAKE_SYSTEM_PROCESSOR STREQUAL "avr")
  set(TANDEM_TARGET avr)
elseif(CMAKE_CROSSCOMPILING AND CMAKE_SYSTEM_PROCESSOR MATCHES "^arm")
  set(TANDEM_TARGET arm)
else()
  set(TANDEM_TARGET host)
endif()

# Every executable of a (sub-)build lands in <build>/bin, so the host build can
# find the cross-built artefacts at fixed paths.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# Warnings are errors on every target.
function(tandem_warnings tgt)
  target_compile_options(${tgt} PRIVATE -Wall -Wextra -Werror -Wshadow)
  if(TANDEM_TARGET STREQUAL "avr")
    target_compile_options(${tgt} PRIVATE -Werror=misspelled-isr)
  endif()
endfunction()

# Freestanding C++14 for code that also runs on the AVR: no exceptions, no RTTI,
# no thread-safe statics (avr-libc has no guard functions), no standard library.
function(tandem_freestanding tgt)
  set_target_properties(${tgt} PROPERTIES CXX_STANDARD 14 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
  target_compile_options(${tgt} PRIVATE $<$<COMPILE_LANGUAGE:CXX>:-fno-exceptions -fno-rtti
                                        -fno-threadsafe-statics>)
endfunction()

# AVR code where flash is the budget (the leader firmware and what it links): one
# section per function/object for --gc-sections, shared prologue/epilogue routines,
# relaxed calls, little inlining, and the options that avr-size showed smaller
# (-mstrict-X, no loop-invariant motion or sinking). No effect on other targets.
function(tandem_avr_size_options tgt)
  if(TANDEM_TARGET STREQUAL "avr")
    target_compile_options(${tgt} PRIVATE -ffunction-sections -fdata-sections -mcall-prologues -mrelax
                                          -finline-limit=6 -mstrict-X -fno-move-loop-invariants -fno-tree-sink)
  endif()
endfunction()

# Host and ARM programs use C++20.
function(tandem_hosted tgt)
  set_target_properties(${tgt} PROPERTIES CXX_STANDARD 20 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
  tandem_warnings(${tgt})
endfunction()

# ARM executables: refuse binaries that pull in libgcc's 64-bit kernel helpers,
# which abort with "A newer kernel is required" on the drones' 2.6 kernels.
function(tandem_arm_binary_check tgt)
  if(TANDEM_TARGET STREQUAL "arm")
    add_custom_command(TARGET ${tgt} POST_BUILD
      COMMAND ${CMAKE_COMMAND} -DBINARY=$<TARGET_FILE:${tgt}>
              -P ${PROJECT_SOURCE_DIR}/cmake/check_arm_binary.cmake
      VERBATIM)
  endif()
endfunction()

# AVR firmware: .hex without the simavr .mmcu section, `avr-size -C` report,
# and a hard budget (bytes) on flash and static RAM.
function(tandem_avr_image tgt flash_budget ram_budget)
  add_custom_command(TARGET ${tgt} POST_BUILD
    COMMAND ${CMAKE_OBJCOPY} -O ihex -R .eeprom -R .mmcu $<TARGET_FILE:${tgt}>
            $<TARGET_FILE_DIR:${tgt}>/$<TARGET_FILE_BASE_NAME:${tgt}>.hex
    COMMAND ${CMAKE_COMMAND} -DELF=$<TARGET_FILE:${tgt}> -DMCU=${AVR_MCU} -DSIZE=${CMAKE_SIZE}
            -DFLASH_BUDGET=${flash_budget} -DRAM_BUDGET=${ram_budget}
            -P ${PROJECT_SOURCE_DIR}/cmake/check_avr_size.cmake
    VERBATIM)
endfunction()

# AVR executables that run under simavr carry a .mmcu tag naming part and clock
# (source: firmware-leader/avr/simavr_mmcu.c, beside the AVR runtime; stripped from the .hex).
function(tandem_avr_simavr_tag tgt)
  set(src ${PROJECT_SOURCE_DIR}/firmware-leader/avr/simavr_mmcu.c)
  target_sources(${tgt} PRIVATE ${src})
  set_source_files_properties(${src} TARGET_DIRECTORY ${tgt}
    PROPERTIES INCLUDE_DIRECTORIES /usr/include/simavr/avr
               COMPILE_DEFINITIONS "TANDEM_AVR_MCU_NAME=\"${AVR_MCU}\"")
  target_link_options(${tgt} PRIVATE -Wl,--undefined=_mmcu,--section-start=.mmcu=0x910000)
endfunction()

# Benchmarks: built and run by `make bench` (target `bench`), never by `make test`.
# They live under tests/, beside their component's tests (tests/<component>/bench_*.cpp),
# are named bench_<area> (scripts/run-benchmarks runs every bench_* it finds) and measure
# with the shared helpers of tandem_test_support (tandem/test/bench.hpp).
function(tandem_add_bench tgt)
  set_target_properties(${tgt} PROPERTIES EXCLUDE_FROM_ALL ON)
  target_link_libraries(${tgt} PRIVATE tandem_test_support)
  tandem_hosted(${tgt})
  add_dependencies(bench ${tgt})
endfunction()
