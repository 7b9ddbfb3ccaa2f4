#include "viewer/world/exact_number.h"

#include <gmp.h>

#include <cmath>
#include <cstring>

namespace nb::viewer {

std::string exactTextOfDouble(double value) {
    if (!std::isfinite(value)) {
        return "0";
    }
    mpq_t q;
    mpq_init(q);
    mpq_set_d(q, value);  // exact: a double is p / 2^k
    char* text = mpq_get_str(nullptr, 10, q);
    std::string result(text);
    void (*freeFunc)(void*, size_t);
    mp_get_memory_functions(nullptr, nullptr, &freeFunc);
    freeFunc(text, std::strlen(text) + 1);
    mpq_clear(q);
    return result;
}

}  // namespace nb::viewer
