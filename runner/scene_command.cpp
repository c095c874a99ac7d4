// lithe scene render ACTIVITY: a labelled picture of a simulator's scene, so that a user can see
// what the state text describes: the floor plan from above, then a front view of every piece of
// furniture with what is on, in, under and beside it.
//
// The geometry comes from the simulator's step metrics (reset option `geometry`; the simbody
// simulator reports it, docs/simbody.md "Geometry metrics"). With --after-plan the episode
// first runs the world model's plan (as lithe solve executes it), then the same actions are
// replayed with geometry on: same seed and actions give the same trajectory. PNG output goes
// through `rsvg-convert` (Debian package librsvg2-bin).
#include <sys/wait.h>
#include <unistd.h>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

#include "activity_source.h"
#include "cli.h"
#include "lithe/host/files.h"
#include "lithe/study/activities.h"
#include "lithe/world/planner.h"
#include "simulator_choice.h"

namespace lithe::runner {

namespace {

struct SceneArgs {
  ActivitySource source;
  std::string activity;
  SimulatorChoice simulator{"simbody", {}};
  uint64_t seed = 0;
  bool after_plan = false;
  std::string out;
};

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

Picture read_metrics(const std::vector<Metric>& metrics) {
  Picture pic;
  for (const Metric& m : metrics) {
    const auto k = parts_of(m.key);
    if (k.size() < 3 || k[0] != "scene") continue;
    if (k[1] == "robot") {
      (k[2] == "x" ? pic.robot.x : pic.robot.y) = m.value;
    } else if (k[1] == "room" && k.size() == 5) {
      Room& r = pic.rooms[std::stoi(k[2])];
      r.name = k[3];
      (k[4] == "x0" ? r.x0 : k[4] == "y0" ? r.y0 : k[4] == "x1" ? r.x1 : r.y1) = m.value;
    } else if (k[1] == "object" && k.size() == 4 && k[3] == "fixed") {
      pic.things[std::stoi(k[2])].fixed = m.value != 0;
    } else if (k[1] == "object" && k.size() == 5) {
      auto& solids = pic.things[std::stoi(k[2])].solids;
      const size_t s = static_cast<size_t>(std::stoi(k[3]));
      if (solids.size() <= s) solids.resize(s + 1);
      Solid& d = solids[s];
      const std::string& f = k[4];
      if (f == "type") d.type = static_cast<int>(m.value);
      if (f.size() == 2 && f[0] == 'p') d.p[f[1] - '0'] = m.value;
      if (f.size() == 2 && f[0] == 'h') d.h[f[1] - '0'] = m.value;
      if (f.size() == 3 && f[0] == 'r') d.r[f[1] - '0'][f[2] - '0'] = m.value;
    }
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
            bool bold = false) {
    out_ << "<text x=\"" << p.x << "\" y=\"" << p.y << "\" font-size=\"" << size
         << "\" font-family=\"sans-serif\" text-anchor=\"" << anchor << "\""
         << (bold ? " font-weight=\"bold\"" : "") << ">" << s << "</text>\n";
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

std::string draw(const Picture& pic, const Spaces& spaces, const StepResult& r,
                 const std::string& title) {
  Svg svg;
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  for (const auto& [i, room] : pic.rooms) {
    x0 = std::min(x0, room.x0), y0 = std::min(y0, room.y0);
    x1 = std::max(x1, room.x1), y1 = std::max(y1, room.y1);
  }
  const double margin = 30, scale = std::min(90.0, 1200.0 / std::max(1.0, x1 - x0));
  const double plan_h = (y1 - y0) * scale;
  auto top = [&](double x, double y) {
    return P2{margin + (x - x0) * scale, margin + 20 + (y1 - y) * scale};
  };
  svg.text({margin, 22}, title, 15, "start", true);
  const FactIndex rel(r.observation.facts);

  // Floor plan from above.
  for (const auto& [i, room] : pic.rooms) {
    const P2 a = top(room.x0, room.y1);
    svg.rect(a.x, a.y, (room.x1 - room.x0) * scale, (room.y1 - room.y0) * scale, "#f7f3ea", "#555");
    svg.text({a.x + 6, a.y + 14}, room.name, 12, "start", true);
  }
  for (int pass = 0; pass < 2; ++pass)  // furniture first, movable things over it
    for (const auto& [i, t] : pic.things) {
      if (t.fixed != (pass == 0) || t.solids.empty()) continue;
      if (t.hi[2] < 1e-3) continue;  // floors are the rooms
      draw_thing(svg, t, i, 0.6, [&](const std::array<double, 3>& w) { return top(w[0], w[1]); });
      const P2 c = top(0.5 * (t.lo[0] + t.hi[0]), 0.5 * (t.lo[1] + t.hi[1]));
      svg.text({c.x, c.y + (t.fixed ? 4 : -6)}, spaces.object_names[static_cast<size_t>(i)],
               t.fixed ? 10 : 8);
    }
  const P2 robot = top(pic.robot.x, pic.robot.y);
  svg.circle(robot, 0.22 * scale, "#4a90d9");
  svg.text({robot.x, robot.y + 4}, "robot", 9);

  // A front view of each piece of furniture with what is over its footprint or related to it.
  const double panel_w = 300;
  const int columns =
      std::max(2, static_cast<int>((2 * margin + (x1 - x0) * scale) / (panel_w + 10)));
  double row_y = margin + 60 + plan_h, row_h = 0, bottom = row_y;
  int panel = 0;
  for (const auto& [f, furniture] : pic.things) {
    if (!furniture.fixed || furniture.hi[2] < 1e-3) continue;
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
    double lo_x = 1e300, hi_x = -1e300, hi_z = 0;
    for (int i : shown) {
      const Thing& t = pic.things.at(i);
      lo_x = std::min(lo_x, t.lo[0]), hi_x = std::max(hi_x, t.hi[0]),
      hi_z = std::max(hi_z, t.hi[2]);
    }
    const double drawing_h = 160,
                 panel_h = drawing_h + 40 + 11 * static_cast<double>(shown.size() - 1);
    if (panel % columns == 0 && panel > 0) row_y += row_h + 10, row_h = 0;
    const double px = margin + (panel % columns) * (panel_w + 10), py = row_y;
    row_h = std::max(row_h, panel_h);
    bottom = std::max(bottom, py + panel_h);
    ++panel;
    svg.rect(px, py, panel_w, panel_h, "#fcfcfc", "#aaa");
    std::string heading = spaces.object_names[static_cast<size_t>(f)];
    for (const auto& [p, b] : rel.of(f))
      if (b < 0 && (p == Predicate::Open || p == Predicate::Dusty || p == Predicate::Stained ||
                    p == Predicate::ToggledOn))
        heading += std::string(", ") + std::string(predicate_name(p));
    svg.text({px + 6, py + 15}, heading, 11, "start", true);
    const double base = py + 25 + drawing_h;
    const double s = std::min((panel_w - 20) / std::max(0.1, hi_x - lo_x),
                              (drawing_h - 10) / std::max(0.1, hi_z));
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
  return svg.document(std::max(margin * 2 + (x1 - x0) * scale, columns * (panel_w + 10) + margin),
                      bottom + margin);
}

// The PNG bytes of `svg`, by rsvg-convert in a private temporary folder; the caller writes them
// to `out` with checked writes.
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

int render(Context& ctx, const SceneArgs& args) {
  const std::filesystem::path out(args.out);
  const bool png = out.extension() == ".png";
  if (!png && out.extension() != ".svg") throw InvalidArgument("--out must end in .svg or .png");
  const ActivityData activity = args.source.load(ctx, args.activity);
  check_categories(ctx, args.simulator, activity);
  auto sim = make_simulator(ctx, args.simulator, activity);
  std::vector<lithe::Action> actions;
  if (args.after_plan) {
    const PlanningWorld planning(ctx, args.simulator, activity);
    const world::World& model = planning.world();
    const world::PlanResult plan = world::plan(model, args.seed);
    if (!plan.found) throw std::runtime_error("no plan for " + activity.name + ": " + plan.reason);
    actions = world::execute(*sim, args.seed, plan.actions).actions;
  }
  Params options;
  options.set("geometry", true);
  const StepResult* r = &sim->reset(args.seed, options);
  for (const lithe::Action& a : actions) r = &sim->step(a);
  const Picture pic = read_metrics(r->info.metrics);
  if (pic.rooms.empty())
    throw InvalidArgument("simulator '" + args.simulator.name +
                          "' reports no scene geometry (reset option 'geometry'); render a "
                          "physical simulator such as simbody");
  const std::string title = activity.name + " (" + args.simulator.name + ", seed " +
                            std::to_string(args.seed) +
                            (args.after_plan ? ", after the plan" : "") + ")";
  const std::string svg = draw(pic, sim->spaces(), *r, title);
  if (!png) {
    host::write_file_atomic(out, svg);
  } else {
    host::write_file_atomic(out, svg_to_png(svg, out));
  }
  if (!ctx.quiet) std::cout << "wrote " << out.string() << "\n";
  return kExitOk;
}

}  // namespace

void add_scene_commands(CLI::App& app, Context& ctx, Action& run) {
  auto* scene = app.add_subcommand("scene", "look at a simulator's scene");
  scene->require_subcommand(1);
  auto args = std::make_shared<SceneArgs>();
  auto* r = scene->add_subcommand(
      "render",
      "a labelled picture: floor plan from above and a front view of each piece of furniture");
  r->add_option("activity", args->activity, "activity name")->required();
  add_simulator_options(r, args->simulator, "simulator plugin");
  args->source.add_to(r);
  add_seed_option(r, args->seed, "episode seed");
  r->add_flag("--after-plan", args->after_plan,
              "run the world model's plan first (as lithe solve does), picture the end");
  r->add_option("--out", args->out, "output file, .svg or .png")->required();
  r->callback([&ctx, &run, args] { run = [&ctx, args] { return render(ctx, *args); }; });
}

}  // namespace lithe::runner
