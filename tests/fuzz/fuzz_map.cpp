/// @file libFuzzer target: the Moving AI map reader (MovingAiMap::parse, which MovingAiMap::load runs
/// on the file's bytes). A map that parses must write out as text that parses to the same map.
#include <cstdint>
#include <cstdlib>
#include <string>

#include "FuzzSupport.h"
#include "sensorplan/core/Error.h"
#include "sensorplan/io/MovingAiMap.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace sensorplan;
    const std::string text(reinterpret_cast<const char*>(data), size);
    try {
        const MovingAiMap map = MovingAiMap::parse(text, "fuzz.map");
        const std::string written = map.text();
        const MovingAiMap again = MovingAiMap::parse(written, "fuzz-written.map");
        if (again.text() != written || again.width() != map.width() || again.height() != map.height())
            std::abort();  // the writer and the reader disagree
    } catch (const InputError&) {
        // the clean refusal
    } catch (const std::exception& e) {
        fuzz::internalError(e);
    }
    return 0;
}
