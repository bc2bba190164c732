// Fuzzes the object-file reader. Malformed input must be rejected with
// ObjectFormatError and nothing else; any other exception, a crash or a
// sanitizer report is a bug. What the reader accepts must survive the round
// trip, since the runtime and sltell trust an object they could read.
#include "roundtrip.h"

#include <cstddef>
#include <cstdint>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    using namespace sheen;
    // A view of the fuzzer's own buffer, not a copy: AddressSanitizer then
    // catches a read even one byte past the end of the input.
    std::string_view text(reinterpret_cast<const char*>(data), size);
    ShaderObject obj;
    try {
        obj = read_object(text);
    } catch (const ObjectFormatError&) {
        return 0;
    }
    fuzz::check_round_trip(obj, "the object read");
    return 0;
}
