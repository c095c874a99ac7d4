// Shapes: how a category's `shape` and `size` (core/world/data/categories.yaml) become a body.
//
// Movable shapes have their origin at the centre of their bounding box (the centre of mass):
//   box        a solid cuboid (food packages, books, cloth, shoes)
//   cylinder   an upright solid cylinder, radius min(x, y) / 2 (bottles, candles, plates)
//   sphere     a ball of radius min(x, y, z) / 2 (fruit, pumpkins, balls)
//   open_box   a floor and four walls, open at the top: a cavity (baskets, buckets, cups)
// Furniture has its origin at the centre of its footprint on the floor and its front (the
// opening, the doors, where the robot stands) towards -y:
//   counter    a solid block with a top (countertops, stoves)
//   table      a top on four legs: a top and a space beneath
//   chair      a seat on four legs with a back
//   sofa       seat, back and arms on short legs
//   bed        a mattress on a frame with legs
//   cabinet    carcass with shelves every ~0.45 m and one hinged door (cabinets, fridges,
//              ovens, dishwashers, washers, dryers)
//   microwave  the cabinet body, standing on a countertop of its room (layout.h)
//   shelf      open-front carcass with boards every ~0.4 m (bookcases)
//   sink       a basin with a back ledge
//   tub        a basin with wide rims (bathtubs)
//   shower     a tray with three walls, open at the front
//   toilet     pedestal, seat and tank
//   window     frame and a sash that slides up (prismatic joint), set in a wall
//   door       frame and a hinged leaf, set in a wall
//   floor      a room floor (the layout sizes it to the room)
#ifndef LITHE_PLUGINS_SIMULATOR_SIMBODY_SHAPES_H_
#define LITHE_PLUGINS_SIMULATOR_SIMBODY_SHAPES_H_

#include <string>
#include <string_view>
#include <vector>

#include "body.h"

namespace lithe::simbody {

// How the layout treats a piece of furniture.
enum class Placing {
  Movable,    // not furniture
  Wall,       // stands with its back against a wall
  Center,     // stands in the middle of the room (tables, chairs)
  InWall,     // set into the front wall (windows, doors)
  OnCounter,  // stands on a countertop of its room if there is one (microwaves)
  Floor,      // the room floor
};

// Every shape name, for error messages and the category table check.
const std::vector<std::string>& shape_names();
bool is_shape(std::string_view shape);
// Movable shapes can be built for any object; furniture shapes only for fixed objects.
bool is_movable_shape(std::string_view shape);
Placing placing_of(std::string_view shape);

// Builds the body of an object of `shape` and `size` (x, y, z metres). Movable shapes get
// `mass`. Throws lithe::InvalidArgument for an unknown shape or a size it cannot take.
Body build_body(const std::string& name, std::string_view shape, V3 size, double mass);

// A room floor: a slab with its top at z = 0 covering [0, w] x [0, d] around its origin, with
// contact probes at most `spacing` apart along its edges.
Body build_floor(const std::string& name, double w, double d, double spacing = 0.15);

}  // namespace lithe::simbody

#endif  // LITHE_PLUGINS_SIMULATOR_SIMBODY_SHAPES_H_
