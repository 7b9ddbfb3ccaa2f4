/// \file
/// How an operator appears in the viewer's menus.
/// \ingroup panels
#pragma once

#include <cstdint>
#include <string>

namespace nb {

/// \addtogroup panels
/// @{

/// The viewer menu an operator appears in (Algorithm is the Algorithms menu).
enum class Menu : std::uint8_t { Scene, Object, Vertex, Algorithm };

/// Generators and mesh/vertex operators take effect at once and update live; algorithms
/// block until finished or popped: from the invoke until the client calls
/// Session::finishOperator (or the user presses "Pop operator", which sends a finish
/// request), the viewer lets no other operator be invoked.
enum class OperatorKind : std::uint8_t { Generator, Mesh, Vertex, Algorithm };

/// A menu entry that invokes the operator. Expects a non-empty label.
struct OperatorSpec {
    /// The menu.
    Menu menu = Menu::Algorithm;
    /// The menu entry's text; not empty.
    std::string label{};
    std::string shortcut{};  ///< e.g. "Ctrl+H"; may be empty
    /// How the operator behaves once invoked.
    OperatorKind kind = OperatorKind::Algorithm;
    std::string submenu{};  ///< "/"-separated path; may be empty
    /// A sentence shown as the menu entry's tooltip.
    std::string description{};

    friend bool operator==(const OperatorSpec&, const OperatorSpec&) = default;
};

/// @}

}  // namespace nb
