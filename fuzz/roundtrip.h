// The object-file round trip both harnesses check: an object that was
// written, or read, must write to text that reads back and writes again to
// the same text. A failure aborts, printing both texts, so that the fuzzer
// records the input.
#pragma once

#include "object.h"

#include <cstdio>
#include <cstdlib>
#include <string>

namespace sheen::fuzz {

// `what` says where `obj` came from, for the report.
inline void check_round_trip(const ShaderObject& obj, const char* what) {
    std::string written = write_object(obj);
    std::string again;
    try {
        again = write_object(read_object(written));
    } catch (const ObjectFormatError& e) {
        std::fprintf(stderr, "round trip of %s: the written object does not read back: %s\n--- written:\n%s",
                     what, e.what(), written.c_str());
        std::abort();
    }
    if (again != written) {
        std::fprintf(stderr, "round trip of %s: writing the object read back gives other text\n--- written:\n%s"
                     "--- read back and written again:\n%s",
                     what, written.c_str(), again.c_str());
        std::abort();
    }
}

}  // namespace sheen::fuzz
