// What the tests that compile shaders from source and run them share:
// compiling text or a file with the compiler's messages in the failure, and
// a host that keeps what the shader prints and reports.
#pragma once

#include "compile.h"
#include "host.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace sheen::testing {

// Compiles the file at `path`, or else `text` as "test.sl", at -O`level`;
// on errors the assertion carries the compiler's messages.
inline ::testing::AssertionResult compile(const std::optional<std::filesystem::path>& path, const std::string& text,
                                          ShaderObject& out, int level) {
    std::ostringstream messages;
    SourceManager sources;
    std::optional<ShaderObject> obj;
    {
        Diagnostics diags(sources, messages);
        CompileOptions o;
        o.optimize = OptimizeOptions::level(level);
        obj = path ? compile_file(path->string(), o, diags) : compile_text("test.sl", text, o, diags);
    }  // the destructor flushes held diagnostics into `messages`
    if (!obj) return ::testing::AssertionFailure() << "compile of " << (path ? path->string() : "test.sl")
                                                   << " failed:\n" << messages.str();
    out = std::move(*obj);
    return ::testing::AssertionSuccess();
}

// A DefaultHost that keeps printf output and errors instead of printing them.
class QuietHost : public DefaultHost {
public:
    std::string printed;
    std::vector<std::string> errors;
    void print(const std::string& text) override { printed += text; }
    void error(const RuntimeError& e) override { errors.push_back(e.message); }
    void warning(const RuntimeError&) override {}
};

}  // namespace sheen::testing
