#include "avr_controller.hpp"

#include AVR_DESIGN_HEADER

// The table is constexpr in flash; the controller keeps a pointer to its first design.
AvrController::AvrController() : law_(AVR_DESIGN_NAMESPACE::table.designs[0]) {}
