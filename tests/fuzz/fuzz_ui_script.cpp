// libFuzzer target for the UI script parser, gp::ui::parse_script (ui/script.hpp).
//
// Oracle: a malformed script may only raise gp::ui::ScriptError, whose message
// starts with "FILE:LINE: "; any other exception, an ASan/UBSan finding or a
// crash is a bug. Every parsed `expect` is then checked against readouts made
// from its own value (a number and a text) — check_expectation must answer
// with a string, never crash.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "script.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > 64 * 1024) return 0;
  const std::string text(reinterpret_cast<const char*>(data), size);
  gp::ui::Script script;
  try {
    script = gp::ui::parse_script(text, "fuzz.gpscript");
  } catch (const gp::ui::ScriptError& e) {
    if (std::string(e.what()).rfind("fuzz.gpscript:", 0) != 0) {
      std::fprintf(stderr, "fuzz_ui_script: error without FILE:LINE: %s\n", e.what());
      std::abort();
    }
    return 0;
  }
  for (const auto& a : script.actions) {
    if (a.line < 1) std::abort();
    if (a.kind != gp::ui::ActionKind::Expect) continue;
    gp::ui::Readout number{true, a.value_is_number ? a.number : 1.0, a.value};
    gp::ui::Readout words{false, 0.0, a.value};
    (void)gp::ui::check_expectation(a, number);
    (void)gp::ui::check_expectation(a, words);
  }
  return 0;
}
