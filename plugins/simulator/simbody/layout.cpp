#include "layout.h"

#include <algorithm>
#include <cmath>

#include "shapes.h"

namespace lithe::simbody {

namespace {

constexpr double kGap = 0.15;         // between neighbouring pieces along a wall
constexpr double kMargin = 0.3;       // from a room's side walls
constexpr double kFrontZone = 1.0;    // along the front wall: windows, doors, the robot
constexpr double kStand = 0.6;        // robot spot, in front of a piece
constexpr double kClearance = 1.0;    // kept clear in front of wall furniture
constexpr double kCenterAisle = 1.2;  // around the middle row
constexpr double kWindowSill = 0.9;   // height of a window's bottom
constexpr double kReachOver = 0.35;   // share of a bridging piece's width in the next room

void shuffle(std::vector<BodyIndex>& v, Rng& rng) {
  // Fisher-Yates with rng() % n: the same sequence on every standard library.
  for (size_t i = v.size(); i > 1; --i) std::swap(v[i - 1], v[rng() % i]);
}

double row_length(const std::vector<BodyIndex>& ids, const Bodies& bodies, double gap) {
  double len = 0;
  for (BodyIndex id : ids) len += bodies[id].size.x;
  return ids.empty() ? 0 : len + gap * static_cast<double>(ids.size() - 1);
}

double max_depth(const std::vector<BodyIndex>& ids, const Bodies& bodies) {
  double d = 0;
  for (BodyIndex id : ids) d = std::max(d, bodies[id].size.y);
  return d;
}

Aabb area(double x0, double y0, double x1, double y1) {
  Aabb a;
  a.add(V3{x0, y0, 0});
  a.add(V3{x1, y1, 0});
  return a;
}

}  // namespace

RoomIndex Layout::room_at(V3 p) const {
  for (RoomIndex r : indices<RoomIndex>(rooms))
    if (rooms[r].contains(p.x, p.y)) return r;
  return RoomIndex{};
}

// Over the size limit, not split yet (issue 24 left the simbody plugin alone; docs/development.md).
// NOLINTNEXTLINE(readability-function-size)
Layout lay_out(Bodies& bodies, const std::vector<Piece>& pieces,
               const IndexedVector<RoomIndex, BodyIndex>& floors, BodyIndex ground,
               const IndexedVector<RoomIndex, std::string>& room_names,
               const std::vector<Bridge>& bridges, Rng& rng) {
  Layout out;
  out.spot.assign(bodies.size(), V3{});
  out.room_of_body.assign(bodies.size(), RoomIndex{});
  out.rooms.resize(room_names.size());
  for (const Piece& p : pieces) out.room_of_body[p.body] = p.room;
  // Rooms go left to right in activity order, except that a bridged room follows the room
  // of the piece that reaches into it.
  std::vector<RoomIndex> order;
  for (RoomIndex r : indices<RoomIndex>(room_names)) order.push_back(r);
  IndexedVector<BodyIndex, int> reach(bodies.size(), 0);  // +1 / -1: reaches right / left
  for (const Bridge& b : bridges) {
    const RoomIndex from = out.room_of_body[b.body];
    auto pos = [&](RoomIndex room) {
      return std::find(order.begin(), order.end(), room) - order.begin();
    };
    if (std::abs(pos(from) - pos(b.room)) != 1) {
      order.erase(order.begin() + pos(b.room));
      order.insert(order.begin() + pos(from) + 1, b.room);
    }
    reach[b.body] = pos(b.room) > pos(from) ? 1 : -1;
  }
  double x0 = 0;
  for (RoomIndex r : order) {
    std::vector<BodyIndex> wall, center, in_wall, on_counter;
    for (const Piece& p : pieces) {
      if (p.room != r) continue;
      switch (placing_of(bodies[p.body].shape)) {
        case Placing::Center:
          center.push_back(p.body);
          break;
        case Placing::InWall:
          in_wall.push_back(p.body);
          break;
        case Placing::OnCounter:
          on_counter.push_back(p.body);
          break;
        default:
          wall.push_back(p.body);
          break;
      }
    }
    // A microwave needs a countertop of its room; without one it stands by the wall.
    std::vector<BodyIndex> counters;
    for (BodyIndex id : wall)
      if (bodies[id].shape == "counter") counters.push_back(id);
    if (counters.empty()) wall.insert(wall.end(), on_counter.begin(), on_counter.end());
    shuffle(wall, rng);
    shuffle(center, rng);
    shuffle(in_wall, rng);
    // Bridging pieces go to the end of their row on the side of the room they reach into.
    for (std::vector<BodyIndex>* row : {&wall, &center}) {
      std::stable_partition(row->begin(), row->end(), [&](BodyIndex id) { return reach[id] >= 0; });
      std::stable_partition(row->begin(), row->end(), [&](BodyIndex id) { return reach[id] <= 0; });
    }

    const double back_len = row_length(wall, bodies, kGap);
    const double center_len = row_length(center, bodies, 0.6);
    const double wall_len = row_length(in_wall, bodies, 0.5);
    const double width = std::max(
        {3.0, back_len + 2 * kMargin, center_len + 2 * kCenterAisle, wall_len + 2 * kMargin});
    double center_d = max_depth(center, bodies);
    const double back_d = max_depth(wall, bodies);
    // A piece reaching in from the next room needs the middle row's depth here too.
    for (const Bridge& b : bridges)
      if (b.room == r) center_d = std::max(center_d, bodies[b.body].size.y);
    const double depth = std::max(3.0, kFrontZone + (center_d > 0 ? center_d + kCenterAisle : 0.8) +
                                           (back_d > 0 ? back_d + kClearance : 0));
    Room room{room_names[r], x0, 0, x0 + width, depth};
    // The centre x of a piece, moved across the shared wall if it bridges.
    auto across = [&](BodyIndex id, double cx) {
      const double w = bodies[id].size.x;
      if (reach[id] > 0) return room.x1 - (0.5 - kReachOver) * w;
      if (reach[id] < 0) return room.x0 + (0.5 - kReachOver) * w;
      return cx;
    };

    // Back wall, facing -y (the body's own front).
    double x = x0 + (width - back_len) / 2;
    for (BodyIndex id : wall) {
      Body& b = bodies[id];
      const double cx = across(id, x + b.size.x / 2), cy = depth - b.size.y / 2;
      const double left = cx - b.size.x / 2;
      b.pose = Frame::at({cx, cy, 0});
      out.spot[id] = {cx, depth - b.size.y - kStand, 0};
      // A door swings out over its own width, from the left edge.
      const double swing = b.joints.empty() ? kClearance : std::max(b.size.x, kClearance);
      out.keep_clear.push_back(
          area(left - 0.05, depth - b.size.y - swing, left + b.size.x, depth - b.size.y));
      x += b.size.x + kGap;
    }
    // Microwaves on the first countertop, left to right from its left end.
    if (!counters.empty()) {
      const Body& c = bodies[counters.front()];
      double mx = c.pose.p.x - c.size.x / 2 + 0.05;
      for (BodyIndex id : on_counter) {
        Body& b = bodies[id];
        const double cx = mx + b.size.x / 2;
        b.pose = Frame::at({cx, c.pose.p.y + (c.size.y - b.size.y) / 2, c.size.z});
        out.spot[id] = {cx, c.pose.p.y - c.size.y / 2 - kStand, 0};
        mx += b.size.x + 0.05;
      }
    }
    // The middle row.
    const double row_y = kFrontZone + kCenterAisle / 2 + center_d / 2;
    x = x0 + (width - center_len) / 2;
    for (BodyIndex id : center) {
      Body& b = bodies[id];
      const double cx = across(id, x + b.size.x / 2), half = b.size.x / 2;
      b.pose = Frame::at({cx, row_y, 0});
      out.spot[id] = {cx, row_y - b.size.y / 2 - kStand, 0};
      out.keep_clear.push_back(area(cx - half - 0.05, row_y - b.size.y / 2 - 0.05, cx + half + 0.05,
                                    row_y + b.size.y / 2 + 0.05));
      x += b.size.x + 0.6;
    }
    // The front wall, turned to face +y into the room.
    x = x0 + (width - wall_len) / 2;
    for (BodyIndex id : in_wall) {
      Body& b = bodies[id];
      const double cx = x + b.size.x / 2;
      const double z = b.shape == "window" ? kWindowSill : 0;
      b.pose = Frame::at({cx, b.size.y / 2, z}, M_PI);
      out.spot[id] = {cx, b.size.y + kStand + 0.2, 0};
      out.keep_clear.push_back(
          area(x - 0.05, 0, x + b.size.x + 0.05, b.size.y + std::max(b.size.x, 0.8)));
      x += b.size.x + 0.5;
    }
    if (floors.contains(r)) {
      const BodyIndex f = floors[r];
      Body floor = build_floor(bodies[f].name, width, depth);
      floor.pose = Frame::at({x0, 0, 0});
      bodies[f] = floor;
      out.room_of_body[f] = r;
      out.spot[f] = {x0 + width / 2, kFrontZone + kCenterAisle / 2, 0};
    }
    out.rooms[r] = room;
    x0 += width;
  }
  double depth = 0;
  for (const Room& r : out.rooms) depth = std::max(depth, r.y1);
  const double apron = 10;  // m of ground around the house; no probes needed along its edges
  Body g = build_floor(bodies[ground].name, x0 + 2 * apron, depth + 2 * apron, apron);
  g.pose = Frame::at({-apron, -apron, 0});
  bodies[ground] = g;
  return out;
}

}  // namespace lithe::simbody
