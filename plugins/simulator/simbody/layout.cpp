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

using Reach = IndexedVector<BodyIndex, int>;  // +1 / -1: a bridging piece reaches right / left

// Rooms go left to right in activity order, except that a bridged room follows the room of the
// piece that reaches into it.
std::vector<RoomIndex> room_order(const IndexedVector<RoomIndex, std::string>& room_names,
                                  const std::vector<Bridge>& bridges,
                                  const IndexedVector<BodyIndex, RoomIndex>& room_of_body,
                                  Reach& reach) {
  std::vector<RoomIndex> order;
  for (RoomIndex r : indices<RoomIndex>(room_names)) order.push_back(r);
  for (const Bridge& b : bridges) {
    const RoomIndex from = room_of_body[b.body];
    auto pos = [&](RoomIndex room) {
      return std::find(order.begin(), order.end(), room) - order.begin();
    };
    if (std::abs(pos(from) - pos(b.room)) != 1) {
      order.erase(order.begin() + pos(b.room));
      order.insert(order.begin() + pos(from) + 1, b.room);
    }
    reach[b.body] = pos(b.room) > pos(from) ? 1 : -1;
  }
  return order;
}

// A room's pieces by where they stand.
struct Rows {
  std::vector<BodyIndex> wall, center, in_wall, on_counter;
  std::vector<BodyIndex> counters;  // of the wall row
};

// Each row shuffled, bridging pieces at the end of their row on the side of the room they reach
// into; a microwave without a countertop in its room stands by the wall.
Rows rows_of(RoomIndex r, const std::vector<Piece>& pieces, const Bodies& bodies,
             const Reach& reach, Rng& rng) {
  Rows rows;
  for (const Piece& p : pieces) {
    if (p.room != r) continue;
    switch (placing_of(bodies[p.body].shape)) {
      case Placing::Center:
        rows.center.push_back(p.body);
        break;
      case Placing::InWall:
        rows.in_wall.push_back(p.body);
        break;
      case Placing::OnCounter:
        rows.on_counter.push_back(p.body);
        break;
      default:
        rows.wall.push_back(p.body);
        break;
    }
  }
  for (BodyIndex id : rows.wall)
    if (bodies[id].shape == "counter") rows.counters.push_back(id);
  if (rows.counters.empty())
    rows.wall.insert(rows.wall.end(), rows.on_counter.begin(), rows.on_counter.end());
  shuffle(rows.wall, rng);
  shuffle(rows.center, rng);
  shuffle(rows.in_wall, rng);
  for (std::vector<BodyIndex>* row : {&rows.wall, &rows.center}) {
    std::stable_partition(row->begin(), row->end(), [&](BodyIndex id) { return reach[id] >= 0; });
    std::stable_partition(row->begin(), row->end(), [&](BodyIndex id) { return reach[id] <= 0; });
  }
  return rows;
}

// One room being laid out from x0: its size from its rows, and the placing of each row.
struct RoomPlan {
  Bodies& bodies;
  Layout& out;
  const Reach& reach;
  double x0 = 0;
  double back_len = 0, center_len = 0, wall_len = 0;  // the rows' lengths
  double center_d = 0;                                // the middle row's depth
  double width = 0, depth = 0;
  Room room;

  // As wide as its longest row needs, as deep as its rows and aisles; a piece reaching in from
  // the next room needs the middle row's depth here too.
  void size(RoomIndex r, const std::string& name, const Rows& rows,
            const std::vector<Bridge>& bridges) {
    back_len = row_length(rows.wall, bodies, kGap);
    center_len = row_length(rows.center, bodies, 0.6);
    wall_len = row_length(rows.in_wall, bodies, 0.5);
    width = std::max(
        {3.0, back_len + 2 * kMargin, center_len + 2 * kCenterAisle, wall_len + 2 * kMargin});
    center_d = max_depth(rows.center, bodies);
    const double back_d = max_depth(rows.wall, bodies);
    for (const Bridge& b : bridges)
      if (b.room == r) center_d = std::max(center_d, bodies[b.body].size.y);
    depth = std::max(3.0, kFrontZone + (center_d > 0 ? center_d + kCenterAisle : 0.8) +
                              (back_d > 0 ? back_d + kClearance : 0));
    room = Room{name, x0, 0, x0 + width, depth};
  }

  // The centre x of a piece, moved across the shared wall if it bridges.
  double across(BodyIndex id, double cx) const {
    const double w = bodies[id].size.x;
    if (reach[id] > 0) return room.x1 - (0.5 - kReachOver) * w;
    if (reach[id] < 0) return room.x0 + (0.5 - kReachOver) * w;
    return cx;
  }

  // Back wall, facing -y (the body's own front).
  void back_wall(const std::vector<BodyIndex>& wall) {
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
  }

  // Microwaves on the first countertop, left to right from its left end.
  void on_counter(const Rows& rows) {
    if (rows.counters.empty()) return;
    const Body& c = bodies[rows.counters.front()];
    double mx = c.pose.p.x - c.size.x / 2 + 0.05;
    for (BodyIndex id : rows.on_counter) {
      Body& b = bodies[id];
      const double cx = mx + b.size.x / 2;
      b.pose = Frame::at({cx, c.pose.p.y + (c.size.y - b.size.y) / 2, c.size.z});
      out.spot[id] = {cx, c.pose.p.y - c.size.y / 2 - kStand, 0};
      mx += b.size.x + 0.05;
    }
  }

  void middle_row(const std::vector<BodyIndex>& center) {
    const double row_y = kFrontZone + kCenterAisle / 2 + center_d / 2;
    double x = x0 + (width - center_len) / 2;
    for (BodyIndex id : center) {
      Body& b = bodies[id];
      const double cx = across(id, x + b.size.x / 2), half = b.size.x / 2;
      b.pose = Frame::at({cx, row_y, 0});
      out.spot[id] = {cx, row_y - b.size.y / 2 - kStand, 0};
      out.keep_clear.push_back(area(cx - half - 0.05, row_y - b.size.y / 2 - 0.05, cx + half + 0.05,
                                    row_y + b.size.y / 2 + 0.05));
      x += b.size.x + 0.6;
    }
  }

  // The front wall, turned to face +y into the room.
  void front_wall(const std::vector<BodyIndex>& in_wall) {
    double x = x0 + (width - wall_len) / 2;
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
  }

  // The room's floor body, when it has one.
  void floor(RoomIndex r, const IndexedVector<RoomIndex, BodyIndex>& floors) {
    if (!floors.contains(r)) return;
    const BodyIndex f = floors[r];
    Body body = build_floor(bodies[f].name, width, depth);
    body.pose = Frame::at({x0, 0, 0});
    bodies[f] = body;
    out.room_of_body[f] = r;
    out.spot[f] = {x0 + width / 2, kFrontZone + kCenterAisle / 2, 0};
  }
};

}  // namespace

RoomIndex Layout::room_at(V3 p) const {
  for (RoomIndex r : indices<RoomIndex>(rooms))
    if (rooms[r].contains(p.x, p.y)) return r;
  return RoomIndex{};
}

Layout lay_out(Bodies& bodies, const std::vector<Piece>& pieces,
               const IndexedVector<RoomIndex, BodyIndex>& floors, BodyIndex ground,
               const IndexedVector<RoomIndex, std::string>& room_names,
               const std::vector<Bridge>& bridges, Rng& rng) {
  Layout out;
  out.spot.assign(bodies.size(), V3{});
  out.room_of_body.assign(bodies.size(), RoomIndex{});
  out.rooms.resize(room_names.size());
  for (const Piece& p : pieces) out.room_of_body[p.body] = p.room;
  Reach reach(bodies.size(), 0);
  const std::vector<RoomIndex> order = room_order(room_names, bridges, out.room_of_body, reach);
  double x0 = 0;
  for (RoomIndex r : order) {
    const Rows rows = rows_of(r, pieces, bodies, reach, rng);
    RoomPlan plan{bodies, out, reach, x0};
    plan.size(r, room_names[r], rows, bridges);
    plan.back_wall(rows.wall);
    plan.on_counter(rows);
    plan.middle_row(rows.center);
    plan.front_wall(rows.in_wall);
    plan.floor(r, floors);
    out.rooms[r] = plan.room;
    x0 += plan.width;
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
