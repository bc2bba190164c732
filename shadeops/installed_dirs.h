// Where an installed Sheen keeps its shared files (the standard shaders, its
// shader headers): PREFIX/share/sheen/LEAF, found from the running program
// or the shared object this code is in, so that an installed tool or
// library finds its own files and not the build tree's it was built in.
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace sheen {

// PREFIX/share/sheen/LEAF when that folder exists, for the first of:
// the running program's PREFIX (PREFIX/bin/slc); the shared object's
// (PREFIX/lib/libsheen.so); the shared object's own folder as a prefix
// (the Python package keeps share/ beside its libsheen). nullopt when none
// exists: running from a build tree.
std::optional<std::string> installed_share_dir(std::string_view leaf);

}  // namespace sheen
