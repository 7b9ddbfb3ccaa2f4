/// \file
/// The value a panel widget holds or reports.
/// \ingroup panels
#pragma once

#include <cstdint>
#include <string>
#include <variant>

namespace nb {

/// \addtogroup panels
/// @{

/// Empty (a button click), a checkbox state, a spin box / slider number, a combo box
/// index, a label text or a file path.
using WidgetValue = std::variant<std::monostate, bool, double, std::uint32_t, std::string>;

/// @}

}  // namespace nb
