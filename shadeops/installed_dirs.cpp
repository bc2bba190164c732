#include "installed_dirs.h"

#include <dlfcn.h>

#include <filesystem>
#include <vector>

namespace sheen {

std::optional<std::string> installed_share_dir(std::string_view leaf) {
    namespace fs = std::filesystem;
    std::error_code ec;
    std::vector<fs::path> prefixes;
    fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    if (!ec) prefixes.push_back(exe.parent_path().parent_path());
    Dl_info info;
    if (dladdr(reinterpret_cast<void*>(&installed_share_dir), &info) && info.dli_fname) {
        fs::path folder = fs::path(info.dli_fname).parent_path();
        prefixes.push_back(folder.parent_path());
        prefixes.push_back(folder);
    }
    for (const fs::path& prefix : prefixes) {
        fs::path dir = prefix / "share" / "sheen" / leaf;
        if (fs::is_directory(dir, ec)) return dir.string();
    }
    return std::nullopt;
}

}  // namespace sheen
