// The floor plan: rooms from the activity's inroom literals as rectangles in a row along x,
// and the furniture of each room placed in it without overlaps.
//
// A room is as wide as its furniture needs. Wall furniture (counters, cabinets, sinks, beds,
// ...) stands along the back wall (high y) facing the room; tables and chairs stand in a row
// in the middle; windows and doors are set into the front wall (y = 0); a microwave stands on
// a countertop of its room. In front of every piece a strip is kept clear (doors swing there,
// the robot stands there), and nothing is put down on the floor inside it.
#ifndef LITHE_PLUGINS_SIMULATOR_SIMBODY_LAYOUT_H_
#define LITHE_PLUGINS_SIMULATOR_SIMBODY_LAYOUT_H_

#include <random>
#include <string>
#include <vector>

#include "body.h"
#include "geometry.h"

namespace lithe::simbody {

using Rng = std::mt19937_64;

struct Room {
  std::string name;
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool contains(double x, double y) const { return x >= x0 && x < x1 && y >= y0 && y < y1; }
};

struct Layout {
  std::vector<Room> rooms;
  std::vector<Aabb> keep_clear;   // floor areas (z ignored) nothing is put down on
  std::vector<V3> spot;           // per body: where the robot stands to reach it (furniture)
  std::vector<int> room_of_body;  // per body: room of furniture and floors, -1 for movables
  // Room containing the point (x, y), -1 outside every room.
  int room_at(V3 p) const;
};

struct Piece {
  int body = -1;
  int room = -1;
};

// A piece of furniture that must reach over into a neighbouring room: an initial state puts
// something under it but on that room's floor (BEHAVIOR's open-plan rooms). The rooms are
// made neighbours and the piece stands at their shared wall, a third of it across.
struct Bridge {
  int body = -1;
  int room = -1;
};

// Poses the furniture bodies of `pieces` and the floor bodies `floors` (one per room, in room
// order), and makes body `ground` the ground around the house, so that nothing pushed out of
// a room falls forever; the order of pieces along a wall is shuffled by `rng`.
Layout lay_out(std::vector<Body>& bodies, const std::vector<Piece>& pieces,
               const std::vector<int>& floors, int ground,
               const std::vector<std::string>& room_names, const std::vector<Bridge>& bridges,
               Rng& rng);

}  // namespace lithe::simbody

#endif  // LITHE_PLUGINS_SIMULATOR_SIMBODY_LAYOUT_H_
