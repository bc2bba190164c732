// How Sheen's tools parse their command lines with CLI11, the same for each:
// --help and --version print their text and exit 0; a usage error prints
// CLI11's message and exits with kExitUsage.
#pragma once

#include <CLI/CLI.hpp>

#include <optional>

namespace sheen::tools {

constexpr int kExitUsage = 2;

// Parses (argc, argv) or a reversed argument vector, as CLI::App::parse takes
// them. Returns the exit status when the tool should stop now.
template <class... CommandLine>
std::optional<int> parse_command_line(CLI::App& app, CommandLine&&... command_line) {
    try {
        app.parse(std::forward<CommandLine>(command_line)...);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForVersion& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        app.exit(e);
        return kExitUsage;
    }
    return std::nullopt;
}

}  // namespace sheen::tools
