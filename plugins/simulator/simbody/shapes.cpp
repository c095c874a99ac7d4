#include "shapes.h"

#include <algorithm>
#include <cmath>

#include "lithe/sdk/error.h"

namespace lithe::simbody {

namespace {

constexpr double kObjectSpacing = 0.08;     // probe spacing on movable objects
constexpr double kFurnitureSpacing = 0.15;  // and on furniture
constexpr double kPanel = 0.02;             // carcass panel thickness

struct ShapeEntry {
  const char* name;
  Placing placing;
};

constexpr ShapeEntry kShapes[] = {
    {"box", Placing::Movable},    {"cylinder", Placing::Movable},
    {"sphere", Placing::Movable}, {"open_box", Placing::Movable},
    {"counter", Placing::Wall},   {"table", Placing::Center},
    {"chair", Placing::Center},   {"sofa", Placing::Wall},
    {"bed", Placing::Wall},       {"cabinet", Placing::Wall},
    {"shelf", Placing::Wall},     {"sink", Placing::Wall},
    {"tub", Placing::Wall},       {"shower", Placing::Wall},
    {"toilet", Placing::Wall},    {"window", Placing::InWall},
    {"door", Placing::InWall},    {"microwave", Placing::OnCounter},
    {"floor", Placing::Floor},
};

const ShapeEntry* find_shape(std::string_view shape) {
  for (const ShapeEntry& e : kShapes)
    if (shape == e.name) return &e;
  return nullptr;
}

// A furniture panel: a box of the base part, given by centre and half size.
void slab(Body& b, V3 center, V3 half) {
  add_box(b.parts.front(), Frame::at(center), half, kFurnitureSpacing);
}

void legs(Body& b, double w, double d, double height, double side) {
  for (int sx = -1; sx <= 1; sx += 2)
    for (int sy = -1; sy <= 1; sy += 2)
      slab(b, {sx * (w / 2 - side / 2), sy * (d / 2 - side / 2), height / 2},
           {side / 2, side / 2, height / 2});
}

// Carcass with `boards` evenly spaced shelves; cavities between them; open front.
void carcass(Body& b, double w, double d, double h, int boards) {
  const double t = kPanel;
  slab(b, {0, 0, t / 2}, {w / 2, d / 2, t / 2});
  slab(b, {0, 0, h - t / 2}, {w / 2, d / 2, t / 2});
  slab(b, {0, d / 2 - t / 2, h / 2}, {w / 2 - t, t / 2, h / 2 - t});
  for (int s = -1; s <= 1; s += 2)
    slab(b, {s * (w / 2 - t / 2), 0, h / 2}, {t / 2, d / 2, h / 2 - t});
  const double inner_hy = (d - t) / 2, inner_cy = -t / 2;
  double floor_z = t;
  for (int k = 1; k <= boards + 1; ++k) {
    const double ceiling = k <= boards ? t + k * (h - 2 * t) / (boards + 1) - t / 2 : h - t;
    b.cavities.push_back({{0, inner_cy, floor_z}, w / 2 - t, inner_hy, ceiling - floor_z});
    if (k <= boards) {
      slab(b, {0, inner_cy, ceiling + t / 2}, {w / 2 - t, inner_hy, t / 2});
      floor_z = ceiling + t;
    }
  }
  b.tops.push_back({{0, 0, h}, w / 2, d / 2});
}

// A leaf hinged at the front-left edge that swings out to -y (cabinet and room doors).
void hinged_leaf(Body& b, V3 hinge, double width, double height, double z0) {
  Joint j;
  j.type = Joint::Type::Revolute;
  j.origin = Frame::at(hinge);
  j.closed = 0;
  j.open = -M_PI / 2;
  j.q = j.closed;
  b.joints.push_back(j);
  Part leaf;
  leaf.joint = static_cast<int>(b.joints.size()) - 1;
  add_box(leaf, Frame::at({width / 2, -kPanel / 2, z0 + height / 2}),
          {width / 2, kPanel / 2, height / 2}, kFurnitureSpacing);
  b.parts.push_back(leaf);
}

int boards_for(double h, double spacing) {
  return std::max(0, static_cast<int>(std::lround(h / spacing)) - 1);
}

void build_movable(Body& b, std::string_view shape, V3 s) {
  Part& p = b.parts.front();
  if (shape == "box") {
    add_box(p, Frame{}, 0.5 * s, kObjectSpacing);
    b.tops.push_back({{0, 0, s.z / 2}, s.x / 2, s.y / 2});
  } else if (shape == "cylinder") {
    const double r = std::min(s.x, s.y) / 2;
    add_cylinder(p, Frame{}, r, s.z / 2, 12);
    b.tops.push_back({{0, 0, s.z / 2}, r * M_SQRT1_2, r * M_SQRT1_2});
  } else if (shape == "sphere") {
    b.sphere_radius = std::min({s.x, s.y, s.z}) / 2;
    add_sphere(p, Frame{}, b.sphere_radius);
  } else {  // open_box
    const double t = std::clamp(0.06 * std::min(s.x, s.y), 0.004, 0.02);
    add_box(p, Frame::at({0, 0, -s.z / 2 + t / 2}), {s.x / 2, s.y / 2, t / 2}, kObjectSpacing);
    for (int k = -1; k <= 1; k += 2) {
      add_box(p, Frame::at({k * (s.x / 2 - t / 2), 0, t / 2}), {t / 2, s.y / 2, (s.z - t) / 2},
              kObjectSpacing);
      add_box(p, Frame::at({0, k * (s.y / 2 - t / 2), t / 2}), {s.x / 2 - t, t / 2, (s.z - t) / 2},
              kObjectSpacing);
    }
    b.cavities.push_back({{0, 0, -s.z / 2 + t}, s.x / 2 - t, s.y / 2 - t, s.z - t});
    b.tops.push_back({{0, 0, s.z / 2}, s.x / 2, s.y / 2});
  }
}

void build_furniture(Body& b, std::string_view shape, V3 s) {
  const double w = s.x, d = s.y, h = s.z;
  if (shape == "counter") {
    slab(b, {0, 0, h / 2}, {w / 2, d / 2, h / 2});
    b.tops.push_back({{0, 0, h}, w / 2, d / 2});
  } else if (shape == "table") {
    const double top = std::min(0.04, 0.1 * h);
    slab(b, {0, 0, h - top / 2}, {w / 2, d / 2, top / 2});
    legs(b, w, d, h - top, 0.05);
    b.tops.push_back({{0, 0, h}, w / 2, d / 2});
    b.beneath.push_back({{0, 0, 0}, w / 2 - 0.08, d / 2 - 0.08, h - top});
  } else if (shape == "chair") {
    const double seat = std::min(0.45, 0.5 * h), back = 0.04;
    slab(b, {0, 0, seat - 0.02}, {w / 2, d / 2, 0.02});
    legs(b, w, d, seat - 0.04, 0.04);
    slab(b, {0, d / 2 - back / 2, (seat + h) / 2}, {w / 2, back / 2, (h - seat) / 2});
    b.tops.push_back({{0, -back / 2, seat}, w / 2, (d - back) / 2});
    b.beneath.push_back({{0, 0, 0}, w / 2 - 0.06, d / 2 - 0.06, seat - 0.04});
  } else if (shape == "sofa") {
    const double leg = 0.1, seat = std::min(0.45, 0.55 * h), back = 0.2;
    const double arm = w > 1.0 ? 0.15 : 0.0;
    slab(b, {0, 0, (leg + seat) / 2}, {w / 2, d / 2, (seat - leg) / 2});
    slab(b, {0, d / 2 - back / 2, (seat + h) / 2}, {w / 2, back / 2, (h - seat) / 2});
    if (arm > 0)
      for (int k = -1; k <= 1; k += 2)
        slab(b, {k * (w / 2 - arm / 2), -back / 2, seat + 0.1}, {arm / 2, (d - back) / 2, 0.1});
    legs(b, w, d, leg, 0.06);
    b.tops.push_back({{0, -back / 2, seat}, w / 2 - arm, (d - back) / 2});
    b.beneath.push_back({{0, 0, 0}, w / 2 - 0.1, d / 2 - 0.1, leg});
  } else if (shape == "bed") {
    const double leg = std::min(0.2, 0.4 * h);
    slab(b, {0, 0, (leg + h) / 2}, {w / 2, d / 2, (h - leg) / 2});
    legs(b, w, d, leg, 0.08);
    b.tops.push_back({{0, 0, h}, w / 2, d / 2});
    b.beneath.push_back({{0, 0, 0}, w / 2 - 0.12, d / 2 - 0.12, leg});
  } else if (shape == "cabinet" || shape == "microwave") {
    carcass(b, w, d, h, boards_for(h, 0.45));
    hinged_leaf(b, {-w / 2, -d / 2, 0}, w, h, 0);
  } else if (shape == "shelf") {
    carcass(b, w, d, h, boards_for(h, 0.4));
  } else if (shape == "sink" || shape == "tub") {
    // A basin: bottom, front and side walls, and a back ledge (sink) or wide rims (tub).
    const double wall = shape == "sink" ? 0.03 : 0.1, bottom = shape == "sink" ? 0.03 : 0.05;
    const double ledge = shape == "sink" ? std::min(0.12, 0.25 * d) : wall;
    slab(b, {0, 0, bottom / 2}, {w / 2, d / 2, bottom / 2});
    slab(b, {0, -(d / 2 - wall / 2), (h + bottom) / 2}, {w / 2, wall / 2, (h - bottom) / 2});
    slab(b, {0, d / 2 - ledge / 2, (h + bottom) / 2}, {w / 2, ledge / 2, (h - bottom) / 2});
    const double inner_d = d - wall - ledge;
    for (int k = -1; k <= 1; k += 2)
      slab(b, {k * (w / 2 - wall / 2), (wall - ledge) / 2, (h + bottom) / 2},
           {wall / 2, inner_d / 2, (h - bottom) / 2});
    b.cavities.push_back({{0, (wall - ledge) / 2, bottom}, w / 2 - wall, inner_d / 2, h - bottom});
    b.tops.push_back({{0, d / 2 - ledge / 2, h}, w / 2, ledge / 2});
    if (shape == "tub") b.tops.push_back({{0, -(d / 2 - wall / 2), h}, w / 2, wall / 2});
  } else if (shape == "shower") {
    const double tray = 0.05, glass = 0.01;
    slab(b, {0, 0, tray / 2}, {w / 2, d / 2, tray / 2});
    slab(b, {0, d / 2 - glass / 2, (h + tray) / 2}, {w / 2, glass / 2, (h - tray) / 2});
    for (int k = -1; k <= 1; k += 2)
      slab(b, {k * (w / 2 - glass / 2), 0, (h + tray) / 2},
           {glass / 2, d / 2 - glass, (h - tray) / 2});
    b.cavities.push_back({{0, 0, tray}, w / 2 - glass, d / 2 - glass, h - tray});
  } else if (shape == "toilet") {
    const double seat = std::min(0.42, 0.6 * h), tank = std::min(0.2, 0.3 * d);
    slab(b, {0, -tank / 2, seat / 2}, {0.4 * w, (d - tank) / 2, seat / 2});
    slab(b, {0, d / 2 - tank / 2, h / 2}, {w / 2, tank / 2, h / 2});
    b.tops.push_back({{0, -tank / 2, seat}, 0.4 * w, (d - tank) / 2});
    b.tops.push_back({{0, d / 2 - tank / 2, h}, w / 2, tank / 2});
  } else if (shape == "window" || shape == "door") {
    const double bar = 0.05;
    for (int k = -1; k <= 1; k += 2)
      slab(b, {k * (w / 2 - bar / 2), 0, h / 2}, {bar / 2, d / 2, h / 2});
    slab(b, {0, 0, h - bar / 2}, {w / 2 - bar, d / 2, bar / 2});
    if (shape == "door") {
      hinged_leaf(b, {-(w / 2 - bar), -d / 2 + kPanel, 0}, w - 2 * bar, h - bar, 0);
    } else {
      // The sash covers the lower half of the opening and slides up over the upper half.
      // Its sill is where a cleaning tool can be laid.
      slab(b, {0, 0, bar / 2}, {w / 2 - bar, d / 2, bar / 2});
      b.tops.push_back({{0, 0, bar}, w / 2 - bar, d / 2});
      const double opening = h - 2 * bar;
      Joint j;
      j.type = Joint::Type::Prismatic;
      j.origin = Frame::at({0, 0, bar});
      j.closed = 0;
      j.open = opening / 2;
      j.q = j.closed;
      b.joints.push_back(j);
      Part sash;
      sash.joint = 0;
      add_box(sash, Frame::at({0, 0, opening / 4}), {w / 2 - bar, 0.015, opening / 4},
              kFurnitureSpacing);
      b.parts.push_back(sash);
    }
  }
}

}  // namespace

const std::vector<std::string>& shape_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> v;
    for (const ShapeEntry& e : kShapes) v.emplace_back(e.name);
    return v;
  }();
  return names;
}

bool is_shape(std::string_view shape) { return find_shape(shape) != nullptr; }

bool is_movable_shape(std::string_view shape) { return placing_of(shape) == Placing::Movable; }

Placing placing_of(std::string_view shape) {
  const ShapeEntry* e = find_shape(shape);
  return e ? e->placing : Placing::Movable;
}

Body build_body(const std::string& name, std::string_view shape, V3 size, double mass) {
  if (!is_shape(shape) || shape == "floor")
    throw InvalidArgument("object '" + name + "': unknown shape '" + std::string(shape) + "'");
  if (!(size.x > 0 && size.y > 0 && size.z > 0))
    throw InvalidArgument("object '" + name + "': shape '" + std::string(shape) +
                          "' needs a positive size");
  Body b;
  b.name = name;
  b.shape = std::string(shape);
  b.size = size;
  b.parts.emplace_back();
  if (is_movable_shape(shape)) {
    if (!(mass > 0)) throw InvalidArgument("object '" + name + "': a movable object needs a mass");
    b.movable = true;
    b.mass = mass;
    build_movable(b, shape, size);
  } else {
    build_furniture(b, shape, size);
  }
  return b;
}

Body build_floor(const std::string& name, double w, double d, double spacing) {
  Body b;
  b.name = name;
  b.shape = "floor";
  b.size = {w, d, 0};
  b.parts.emplace_back();
  // Thick enough that nothing falls through it; its top is the room's floor at z = 0.
  add_box(b.parts.front(), Frame::at({w / 2, d / 2, -0.1}), {w / 2, d / 2, 0.1}, spacing);
  b.tops.push_back({{w / 2, d / 2, 0}, w / 2, d / 2});
  return b;
}

}  // namespace lithe::simbody
