// An Execution of a shader compiled from source text, with a host that
// keeps what it prints and reports: what the tests that run one shader on
// grids they make share.
#pragma once

#include "compile_testing.h"
#include "execute.h"
#include "shader.h"

#include <gtest/gtest.h>

#include <memory>
#include <optional>
#include <string>

namespace sheen::testing {

struct Runner {
    QuietHost host;
    std::unique_ptr<ShaderInstance> instance;
    std::unique_ptr<Execution> exec;

    explicit Runner(const std::string& source, ShadingOptions options = {}) {
        ShaderObject obj;
        EXPECT_TRUE(compile(std::nullopt, source, obj, 2));
        instance = std::make_unique<ShaderInstance>(std::make_shared<const ShaderMaster>(std::move(obj)));
        exec = std::make_unique<Execution>(*instance, host, options);
    }
};

}  // namespace sheen::testing
