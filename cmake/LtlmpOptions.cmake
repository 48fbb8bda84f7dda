# Warnings and sanitizers as INTERFACE targets, linked PRIVATE by our own
# targets only: third-party headers come in as SYSTEM includes and never fail
# the -Werror build.
add_library(ltlmp_warnings INTERFACE)
target_compile_options(ltlmp_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
  -Wnon-virtual-dtor -Wold-style-cast -Wcast-align -Woverloaded-virtual
  -Wnull-dereference -Wdouble-promotion -Wimplicit-fallthrough
  $<$<BOOL:${LTLMP_WERROR}>:-Werror>
  # GCC 12 reports -Wrestrict on std::string concatenation at -O2/-O3 where
  # there is none (GCC bug 105329).
  $<$<AND:$<CXX_COMPILER_ID:GNU>,$<VERSION_LESS:$<CXX_COMPILER_VERSION>,13>>:-Wno-restrict>)

add_library(ltlmp_sanitizers INTERFACE)
if(LTLMP_FUZZ)
  # The fuzz build (fuzz/CMakeLists.txt): libFuzzer's coverage in every one
  # of our libraries, ASan and UBSan as in the asan preset.
  target_compile_options(ltlmp_sanitizers INTERFACE
    -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  target_link_options(ltlmp_sanitizers INTERFACE -fsanitize=address,undefined)
elseif(LTLMP_TSAN)
  # The tsan preset: ThreadSanitizer on the calls-from-threads tests.
  target_compile_options(ltlmp_sanitizers INTERFACE -fsanitize=thread -fno-omit-frame-pointer
    "SHELL:-include ${CMAKE_CURRENT_LIST_DIR}/tsan_shared_ptr.hpp")
  target_link_options(ltlmp_sanitizers INTERFACE -fsanitize=thread)
elseif(LTLMP_SANITIZE)
  target_compile_options(ltlmp_sanitizers INTERFACE
    -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  target_link_options(ltlmp_sanitizers INTERFACE -fsanitize=address,undefined)
endif()

# Exported (empty for consumers: the options are BUILD_INTERFACE only) so that
# installed targets may name them in their link interface.
install(TARGETS ltlmp_warnings ltlmp_sanitizers EXPORT ltlmpTargets)

# Internal header-only helpers shared by the libraries' readers
# (libs/detail/include: ltlmp/detail/yaml_keys.hpp). Linked as
# $<BUILD_INTERFACE:ltlmp_detail>, never installed as headers.
add_library(ltlmp_detail INTERFACE)
target_include_directories(ltlmp_detail INTERFACE $<BUILD_INTERFACE:${CMAKE_CURRENT_LIST_DIR}/../libs/detail/include>)
install(TARGETS ltlmp_detail EXPORT ltlmpTargets)
