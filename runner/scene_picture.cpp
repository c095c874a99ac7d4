// The picture `lithe scene render` draws and Python's Env.render returns, from a simulator's
// geometry metrics (docs/simbody.md "Geometry metrics"): the floor plan from above, then a front
// view of every piece of furniture with what is on, in, under and beside it.
#include "lithe/runner/scene_picture.h"

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>

#include "lithe/host/files.h"

namespace lithe::runner {

namespace {

struct P2 {
  double x = 0, y = 0;
};

struct Solid {
  int type = 0;  // 0 box, 1 cylinder (axis = local z), 2 sphere; as the simbody plugin reports
  double p[3] = {0, 0, 0}, h[3] = {0, 0, 0}, r[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
};

struct Thing {
  bool fixed = false;
  std::vector<Solid> solids;
  double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
};

struct Room {
  std::string name;
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};

struct Picture {
  std::map<int, Room> rooms;
  std::map<int, Thing> things;  // by action object
  P2 robot;
};

// Splits "scene/object/3/0/p1" into its '/'-separated parts.
std::vector<std::string> parts_of(const std::string& key) {
  std::vector<std::string> out;
  std::stringstream ss(key);
  for (std::string part; std::getline(ss, part, '/');) out.push_back(part);
  return out;
}

// Points on a solid's surface that outline it from any side.
std::vector<std::array<double, 3>> outline(const Solid& s) {
  std::vector<std::array<double, 3>> local;
  if (s.type == 0) {
    for (int i = 0; i < 8; ++i)
      local.push_back(
          {(i & 1 ? 1 : -1) * s.h[0], (i & 2 ? 1 : -1) * s.h[1], (i & 4 ? 1 : -1) * s.h[2]});
  } else {
    const int n = 16;
    for (int i = 0; i < n; ++i) {
      const double a = 2 * M_PI * i / n, c = std::cos(a), d = std::sin(a);
      if (s.type == 1) {
        for (int z = -1; z <= 1; z += 2) local.push_back({s.h[0] * c, s.h[0] * d, z * s.h[2]});
      } else {  // a sphere looks round from every side: circles in the three planes
        local.push_back({s.h[0] * c, s.h[0] * d, 0});
        local.push_back({s.h[0] * c, 0, s.h[0] * d});
        local.push_back({0, s.h[0] * c, s.h[0] * d});
      }
    }
  }
  std::vector<std::array<double, 3>> world;
  for (const auto& q : local) {
    std::array<double, 3> w{};
    for (int i = 0; i < 3; ++i)
      w[static_cast<size_t>(i)] = s.p[i] + s.r[i][0] * q[0] + s.r[i][1] * q[1] + s.r[i][2] * q[2];
    world.push_back(w);
  }
  return world;
}

// One solid's field (type, p0.., h0.., r00..) from a scene/object/<i>/<solid>/<field> metric.
void read_solid_field(Solid& d, const std::string& f, double value) {
  if (f == "type") d.type = static_cast<int>(value);
  if (f.size() == 2 && f[0] == 'p') d.p[f[1] - '0'] = value;
  if (f.size() == 2 && f[0] == 'h') d.h[f[1] - '0'] = value;
  if (f.size() == 3 && f[0] == 'r') d.r[f[1] - '0'][f[2] - '0'] = value;
}

// One scene/... metric (its key in parts) into the picture.
void read_metric(Picture& pic, const std::vector<std::string>& k, double value) {
  if (k[1] == "robot") {
    (k[2] == "x" ? pic.robot.x : pic.robot.y) = value;
  } else if (k[1] == "room" && k.size() == 5) {
    Room& r = pic.rooms[std::stoi(k[2])];
    r.name = k[3];
    (k[4] == "x0" ? r.x0 : k[4] == "y0" ? r.y0 : k[4] == "x1" ? r.x1 : r.y1) = value;
  } else if (k[1] == "object" && k.size() == 4 && k[3] == "fixed") {
    pic.things[std::stoi(k[2])].fixed = value != 0;
  } else if (k[1] == "object" && k.size() == 5) {
    auto& solids = pic.things[std::stoi(k[2])].solids;
    const size_t s = static_cast<size_t>(std::stoi(k[3]));
    if (solids.size() <= s) solids.resize(s + 1);
    read_solid_field(solids[s], k[4], value);
  }
}

Picture read_metrics(const std::vector<Metric>& metrics) {
  Picture pic;
  for (const Metric& m : metrics) {
    const auto k = parts_of(m.key);
    if (k.size() < 3 || k[0] != "scene") continue;
    read_metric(pic, k, m.value);
  }
  for (auto& [i, t] : pic.things)
    for (const Solid& s : t.solids)
      for (const auto& w : outline(s))
        for (size_t a = 0; a < 3; ++a) {
          t.lo[a] = std::min(t.lo[a], w[a]);
          t.hi[a] = std::max(t.hi[a], w[a]);
        }
  return pic;
}

double cross(P2 o, P2 a, P2 b) { return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x); }

// Convex hull (monotone chain), counter-clockwise.
std::vector<P2> hull(std::vector<P2> pts) {
  std::sort(pts.begin(), pts.end(),
            [](P2 a, P2 b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
  if (pts.size() < 3) return pts;
  std::vector<P2> h(2 * pts.size());
  size_t k = 0;
  for (size_t i = 0; i < pts.size(); ++i) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], pts[i]) <= 0) --k;
    h[k++] = pts[i];
  }
  for (size_t i = pts.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && cross(h[k - 2], h[k - 1], pts[i - 1]) <= 0) --k;
    h[k++] = pts[i - 1];
  }
  h.resize(k - 1);
  return h;
}

const char* const kPalette[] = {"#e07a5f", "#3d85c6", "#81b29a", "#f2cc8f", "#9c6fbe",
                                "#e9a23b", "#5fa8d3", "#c0504d", "#6aa84f", "#b45f06"};

class Svg {
 public:
  void polygon(const std::vector<P2>& pts, const std::string& fill, const std::string& stroke,
               double opacity) {
    out_ << "<polygon points=\"";
    for (const P2& p : pts) out_ << p.x << "," << p.y << " ";
    out_ << "\" fill=\"" << fill << "\" fill-opacity=\"" << opacity << "\" stroke=\"" << stroke
         << "\" stroke-width=\"0.8\"/>\n";
  }
  void rect(double x, double y, double w, double h, const std::string& fill,
            const std::string& stroke) {
    out_ << "<rect x=\"" << x << "\" y=\"" << y << "\" width=\"" << w << "\" height=\"" << h
         << "\" fill=\"" << fill << "\" stroke=\"" << stroke << "\"/>\n";
  }
  void circle(P2 c, double r, const std::string& fill) {
    out_ << "<circle cx=\"" << c.x << "\" cy=\"" << c.y << "\" r=\"" << r << "\" fill=\"" << fill
         << "\"/>\n";
  }
  void text(P2 p, const std::string& s, double size, const std::string& anchor = "middle",
            bool bold = false, const char* css_class = nullptr) {
    out_ << "<text x=\"" << p.x << "\" y=\"" << p.y << "\" font-size=\"" << size
         << "\" font-family=\"sans-serif\" text-anchor=\"" << anchor << "\""
         << (bold ? " font-weight=\"bold\"" : "")
         << (css_class ? std::string(" class=\"") + css_class + "\"" : std::string()) << ">" << s
         << "</text>\n";
  }
  void line(P2 a, P2 b, const std::string& stroke) {
    out_ << "<line x1=\"" << a.x << "\" y1=\"" << a.y << "\" x2=\"" << b.x << "\" y2=\"" << b.y
         << "\" stroke=\"" << stroke << "\" stroke-width=\"0.6\"/>\n";
  }
  std::string document(double w, double h) const {
    std::ostringstream d;
    d << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << w << "\" height=\"" << h
      << "\" viewBox=\"0 0 " << w << " " << h << "\">\n<rect width=\"100%\" height=\"100%\" "
      << "fill=\"white\"/>\n"
      << out_.str() << "</svg>\n";
    return d.str();
  }

 private:
  std::ostringstream out_;
};

// What the state says about one object: (predicate, other object), other -1 for its unary
// states and the robot's relations.
using Said = std::vector<std::pair<Predicate, int>>;

// The facts by the object they are about.
class FactIndex {
 public:
  explicit FactIndex(const std::vector<Fact>& facts) {
    for (const Fact& f : facts) by_object_[f.a].push_back({f.predicate, f.b});
  }
  const Said& of(int object) const {
    static const Said nothing;
    const auto it = by_object_.find(object);
    return it == by_object_.end() ? nothing : it->second;
  }

 private:
  std::map<int, Said> by_object_;
};

std::string color(int i) { return kPalette[static_cast<size_t>(i) % 10]; }

// A label's box: centred text at (x, baseline y), `size` px; glyphs taken as 0.62 em wide
// (DejaVu Sans, rsvg's sans-serif, averages under that on names like "countertop_1").
struct Box {
  double x0, y0, x1, y1;
  bool overlaps(const Box& o) const { return x0 < o.x1 && o.x0 < x1 && y0 < o.y1 && o.y0 < y1; }
};
Box label_box(P2 at, size_t chars, double size) {
  const double w = 0.62 * size * static_cast<double>(chars);
  return {at.x - 0.5 * w, at.y - 0.8 * size, at.x + 0.5 * w, at.y + 0.25 * size};
}

// Labels of the floor plan placed so that none overlaps another or a room's name: each at its
// anchor if free, else at the nearest free spot on rings of candidates around it, inside
// `bounds`; greedy, in the order given (furniture first, so it keeps its place).
class LabelPlacer {
 public:
  explicit LabelPlacer(Box bounds) : bounds_(bounds) {}
  void block(Box b) { taken_.push_back(b); }
  P2 place(P2 anchor, size_t chars, double size) {
    const double step = 1.1 * size;
    for (int ring = 0; ring < 60; ++ring) {
      const int per_ring = ring == 0 ? 1 : 8 * ring;
      for (int k = 0; k < per_ring; ++k) {
        // Around the ring from straight up (a label stays above its thing when it can).
        const double a = -M_PI / 2 + 2 * M_PI * k / per_ring;
        const P2 at{anchor.x + ring * step * 1.6 * std::cos(a),
                    anchor.y + ring * step * std::sin(a)};
        const Box b = label_box(at, chars, size);
        if (b.x0 < bounds_.x0 || b.x1 > bounds_.x1 || b.y0 < bounds_.y0 || b.y1 > bounds_.y1)
          continue;
        if (std::none_of(taken_.begin(), taken_.end(),
                         [&](const Box& t) { return t.overlaps(b); })) {
          taken_.push_back(b);
          return at;
        }
      }
    }
    // A crowded plan: below everything placed so far.
    double bottom = bounds_.y0;
    for (const Box& t : taken_) bottom = std::max(bottom, t.y1);
    const P2 at{anchor.x, bottom + size};
    taken_.push_back(label_box(at, chars, size));
    return at;
  }

 private:
  Box bounds_;
  std::vector<Box> taken_;
};

// Each solid of a thing as the hull of its outline, projected by `to_2d` (world point to
// picture point); furniture in wood colours with `fixed_opacity`, movable things in their own.
template <class Project>
void draw_thing(Svg& svg, const Thing& t, int i, double fixed_opacity, Project&& to_2d) {
  for (const Solid& s : t.solids) {
    std::vector<P2> pts;
    for (const auto& w : outline(s)) pts.push_back(to_2d(w));
    svg.polygon(hull(pts), t.fixed ? "#d9c7a7" : color(i), t.fixed ? "#8b6f47" : "#333",
                t.fixed ? fixed_opacity : 0.85);
  }
}

// The floor plan's extent and scale, and a point of it seen from above.
struct PlanView {
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  double margin = 30, scale = 0;
  P2 top(double x, double y) const {
    return P2{margin + (x - x0) * scale, margin + 20 + (y1 - y) * scale};
  }
};

// Floor plan from above; the labels go on top once every shape is drawn.
void draw_plan(Svg& svg, const Picture& pic, const Spaces& spaces, const PlanView& v) {
  const double margin = v.margin, scale = v.scale;
  auto top = [&](double x, double y) { return v.top(x, y); };
  const P2 plan_lo = top(v.x0, v.y1), plan_hi = top(v.x1, v.y0);
  LabelPlacer labels(
      {plan_lo.x - margin + 2, plan_lo.y - 4, plan_hi.x + margin - 2, plan_hi.y + margin - 2});
  for (const auto& [i, room] : pic.rooms) {
    const P2 a = top(room.x0, room.y1);
    svg.rect(a.x, a.y, (room.x1 - room.x0) * scale, (room.y1 - room.y0) * scale, "#f7f3ea", "#555");
    labels.block(
        {a.x + 6, a.y + 2, a.x + 6 + 0.7 * 12 * static_cast<double>(room.name.size()), a.y + 17});
  }
  struct Label {
    P2 anchor;
    std::string text;
    double size;
  };
  std::vector<Label> wanted;
  for (int pass = 0; pass < 2; ++pass)  // furniture first, movable things over it
    for (const auto& [i, t] : pic.things) {
      if (t.fixed != (pass == 0) || t.solids.empty()) continue;
      if (t.hi[2] < 1e-3) continue;  // floors are the rooms
      draw_thing(svg, t, i, 0.6, [&](const std::array<double, 3>& w) { return top(w[0], w[1]); });
      const P2 c = top(0.5 * (t.lo[0] + t.hi[0]), 0.5 * (t.lo[1] + t.hi[1]));
      wanted.push_back({{c.x, c.y + (t.fixed ? 4 : -6)},
                        spaces.object_names[static_cast<size_t>(i)],
                        t.fixed ? 10.0 : 8.0});
    }
  const P2 robot = top(pic.robot.x, pic.robot.y);
  svg.circle(robot, 0.22 * scale, "#4a90d9");
  wanted.push_back({{robot.x, robot.y + 4}, "robot", 9});
  for (const Label& l : wanted) {
    const P2 at = labels.place(l.anchor, l.text.size(), l.size);
    if (std::hypot(at.x - l.anchor.x, at.y - l.anchor.y) > 1.5 * l.size)
      svg.line({at.x, at.y + 0.25 * l.size}, {l.anchor.x, l.anchor.y - 0.3 * l.size}, "#777");
    svg.text(at, l.text, l.size, "middle", false, "plan-label");
  }
  for (const auto& [i, room] : pic.rooms) {  // over the furniture, which may stand in a corner
    const P2 a = top(room.x0, room.y1);
    svg.text({a.x + 6, a.y + 14}, room.name, 12, "start", true);
  }
}

// Piece of furniture f and what is over its footprint or related to it (f first).
std::vector<int> shown_with(int f, const Thing& furniture, const Picture& pic,
                            const FactIndex& rel) {
  std::vector<int> shown{f};
  for (const auto& [i, t] : pic.things) {
    if (t.fixed || t.solids.empty()) continue;
    const double cx = 0.5 * (t.lo[0] + t.hi[0]), cy = 0.5 * (t.lo[1] + t.hi[1]);
    bool related = false;
    for (const auto& [p, b] : rel.of(i)) related |= b == f;
    if (related || (cx > furniture.lo[0] && cx < furniture.hi[0] && cy > furniture.lo[1] &&
                    cy < furniture.hi[1] && t.lo[2] < furniture.hi[2] + 0.6))
      shown.push_back(i);
  }
  return shown;
}

// One front-view panel at (px, py) of size panel_w x panel_h, with a drawing drawing_h high.
void draw_panel(Svg& svg, const Picture& pic, const Spaces& spaces, const FactIndex& rel, int f,
                const std::vector<int>& shown, double px, double py, double panel_w, double panel_h,
                double drawing_h) {
  double lo_x = 1e300, hi_x = -1e300, hi_z = 0;
  for (int i : shown) {
    const Thing& t = pic.things.at(i);
    lo_x = std::min(lo_x, t.lo[0]), hi_x = std::max(hi_x, t.hi[0]), hi_z = std::max(hi_z, t.hi[2]);
  }
  svg.rect(px, py, panel_w, panel_h, "#fcfcfc", "#aaa");
  std::string heading = spaces.object_names[static_cast<size_t>(f)];
  for (const auto& [p, b] : rel.of(f))
    if (b < 0 && (p == Predicate::Open || p == Predicate::Dusty || p == Predicate::Stained ||
                  p == Predicate::ToggledOn))
      heading += std::string(", ") + std::string(predicate_name(p));
  svg.text({px + 6, py + 15}, heading, 11, "start", true);
  const double base = py + 25 + drawing_h;
  const double s =
      std::min((panel_w - 20) / std::max(0.1, hi_x - lo_x), (drawing_h - 10) / std::max(0.1, hi_z));
  auto front = [&](double x, double z) { return P2{px + 10 + (x - lo_x) * s, base - z * s}; };
  svg.rect(px + 4, base, panel_w - 8, 1, "#666", "#666");
  int label = 0;
  for (int i : shown) {
    const Thing& t = pic.things.at(i);
    draw_thing(svg, t, i, 0.5, [&](const std::array<double, 3>& w) { return front(w[0], w[2]); });
    if (i == f) continue;
    // Where it is relative to this piece, as the state says.
    std::string where;
    for (const auto& [p, b] : rel.of(i))
      if (b == f) where += (where.empty() ? ": " : ", ") + std::string(predicate_name(p));
    const P2 c = front(0.5 * (t.lo[0] + t.hi[0]), t.hi[2]);
    svg.text({c.x, c.y - 3}, std::to_string(++label), 9);
    svg.text({px + 8, base + 14 + (label - 1) * 11},
             std::to_string(label) + " " + spaces.object_names[static_cast<size_t>(i)] + where, 9,
             "start");
  }
}

std::string draw(const Picture& pic, const Spaces& spaces, const StepResult& r,
                 const std::string& title) {
  Svg svg;
  PlanView v;
  for (const auto& [i, room] : pic.rooms) {
    v.x0 = std::min(v.x0, room.x0), v.y0 = std::min(v.y0, room.y0);
    v.x1 = std::max(v.x1, room.x1), v.y1 = std::max(v.y1, room.y1);
  }
  const double margin = v.margin, x0 = v.x0, y0 = v.y0, x1 = v.x1, y1 = v.y1;
  const double scale = std::min(90.0, 1200.0 / std::max(1.0, x1 - x0));
  v.scale = scale;
  const double plan_h = (y1 - y0) * scale;
  svg.text({margin, 22}, title, 15, "start", true);
  const FactIndex rel(r.observation.facts);
  draw_plan(svg, pic, spaces, v);

  // A front view of each piece of furniture with what is over its footprint or related to it.
  const double panel_w = 300;
  const int columns =
      std::max(2, static_cast<int>((2 * margin + (x1 - x0) * scale) / (panel_w + 10)));
  double row_y = margin + 60 + plan_h, row_h = 0, bottom = row_y;
  int panel = 0;
  for (const auto& [f, furniture] : pic.things) {
    if (!furniture.fixed || furniture.hi[2] < 1e-3) continue;
    const std::vector<int> shown = shown_with(f, furniture, pic, rel);
    const double drawing_h = 160,
                 panel_h = drawing_h + 40 + 11 * static_cast<double>(shown.size() - 1);
    if (panel % columns == 0 && panel > 0) row_y += row_h + 10, row_h = 0;
    const double px = margin + (panel % columns) * (panel_w + 10), py = row_y;
    row_h = std::max(row_h, panel_h);
    bottom = std::max(bottom, py + panel_h);
    ++panel;
    draw_panel(svg, pic, spaces, rel, f, shown, px, py, panel_w, panel_h, drawing_h);
  }
  return svg.document(std::max(margin * 2 + (x1 - x0) * scale, columns * (panel_w + 10) + margin),
                      bottom + margin);
}

}  // namespace

std::string scene_svg(const StepResult& r, const Spaces& spaces, const std::string& title) {
  const Picture pic = read_metrics(r.info.metrics);
  if (pic.rooms.empty()) return "";
  return draw(pic, spaces, r, title);
}

std::string svg_to_png(const std::string& svg, const std::filesystem::path& out) {
  namespace fs = std::filesystem;
  const fs::path tmp = fs::temp_directory_path() / ("lithe_scene_" + std::to_string(::getpid()));
  fs::create_directories(tmp);
  struct Cleanup {
    fs::path dir;
    ~Cleanup() {
      std::error_code ec;
      fs::remove_all(dir, ec);
    }
  } cleanup{tmp};
  host::write_file_atomic(tmp / "scene.svg", svg);
  const std::string cmd = "rsvg-convert -o '" + (tmp / "scene.png").string() + "' '" +
                          (tmp / "scene.svg").string() + "' 2>'" + (tmp / "err.txt").string() + "'";
  const int status = std::system(cmd.c_str());
  const int rc = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  if (rc == 127)
    throw std::runtime_error("writing " + out.string() +
                             " needs rsvg-convert, which is not installed (apt-get install "
                             "librsvg2-bin); or write .svg");
  std::ifstream err(tmp / "err.txt");
  std::string why((std::istreambuf_iterator<char>(err)), std::istreambuf_iterator<char>());
  while (!why.empty() && why.back() == '\n') why.pop_back();
  if (rc != 0)
    throw std::runtime_error("rsvg-convert failed to make " + out.string() + " (exit code " +
                             std::to_string(rc) + (why.empty() ? "" : ": " + why) + ")");
  std::ifstream png(tmp / "scene.png", std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(png)), std::istreambuf_iterator<char>());
}

}  // namespace lithe::runner
