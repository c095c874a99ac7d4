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
#include "index.h"

namespace lithe::simbody {

using Rng = std::mt19937_64;

struct Room {
  std::string name;
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool contains(double x, double y) const { return x >= x0 && x < x1 && y >= y0 && y < y1; }
};

struct Layout {
  IndexedVector<RoomIndex, Room> rooms;
  std::vector<Aabb> keep_clear;  // floor areas (z ignored) nothing is put down on
  // Per body: where the robot stands to reach it (furniture), and the room of furniture and
  // floors (invalid for movables).
  IndexedVector<BodyIndex, V3> spot;
  IndexedVector<BodyIndex, RoomIndex> room_of_body;
  // Room containing the point (x, y), invalid outside every room.
  RoomIndex room_at(V3 p) const;
};

struct Piece {
  BodyIndex body;
  RoomIndex room;
};

// A piece of furniture that must reach over into a neighbouring room: an initial state puts
// something under it but on that room's floor (BEHAVIOR's open-plan rooms). The rooms are
// made neighbours and the piece stands at their shared wall, a third of it across.
struct Bridge {
  BodyIndex body;
  RoomIndex room;
};

// Poses the furniture bodies of `pieces` and the floor bodies `floors` (one per room, in room
// order), and makes body `ground` the ground around the house, so that nothing pushed out of
// a room falls forever; the order of pieces along a wall is shuffled by `rng`.
Layout lay_out(Bodies& bodies, const std::vector<Piece>& pieces,
               const IndexedVector<RoomIndex, BodyIndex>& floors, BodyIndex ground,
               const IndexedVector<RoomIndex, std::string>& room_names,
               const std::vector<Bridge>& bridges, Rng& rng);

}  // namespace lithe::simbody

#endif  // LITHE_PLUGINS_SIMULATOR_SIMBODY_LAYOUT_H_
