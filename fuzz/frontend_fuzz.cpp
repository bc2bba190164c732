// Fuzzes the front end: the input is compiled as the shader "fuzz.sl"
// (preprocess, lex, parse, check, lower, optimize at -O2). Errors in the
// input are fine; an exception escaping the compiler, a crash or a
// sanitizer report is a bug. A shader that compiles must also survive the
// object-file round trip, and specialization with its default values
// (which optimizes again, with the parameters folded).
#include "compile.h"
#include "roundtrip.h"
#include "shader.h"

#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    using namespace sheen;
    std::string text(reinterpret_cast<const char*>(data), size);
    SourceManager sources;
    // The diagnostics are not checked, but writing them runs the code that
    // quotes source lines and places carets.
    std::ostringstream messages;
    Diagnostics diags(sources, messages);
    // Default options: no -I, so an #include resolves only against Sheen's own
    // include directory and a missing file must be an ordinary error.
    std::optional<ShaderObject> obj = compile_text("fuzz.sl", text, CompileOptions{}, diags);
    if (!obj) return 0;
    fuzz::check_round_trip(*obj, "the compiled shader");
    ShaderInstance instance(std::make_shared<const ShaderMaster>(*obj));
    instance.specialize();
    return 0;
}
