#include "lithe/world/planner.h"

#include <algorithm>
#include <cstring>
#include <queue>
#include <unordered_map>

#include "lithe/world/episode.h"
#include "lithe/world/goal.h"
#include "lithe/world/symbolic.h"

namespace lithe::world {

namespace {

struct Node {
  SymbolicState kin;
  SharedState shared;
  int32_t parent = -1;
  Action action{};
  int32_t g = 0;
};

// The bytes that identify a state: the first n resting places, the robot, the unary states
// and the hand.
std::string key_of(const Node& node, int n) {
  std::string k;
  k.resize(static_cast<size_t>(n) * sizeof(Resting) + 2 + sizeof(node.shared.unary) + 1);
  char* p = k.data();
  for (int i = 0; i < n; ++i, p += sizeof(Resting))
    std::memcpy(p, &node.kin.rest[static_cast<size_t>(i)], sizeof(Resting));
  *p++ = static_cast<char>(node.kin.robot_at);
  *p++ = static_cast<char>(node.kin.robot_room);
  std::memcpy(p, node.shared.unary.data(), sizeof(node.shared.unary));
  p += sizeof(node.shared.unary);
  *p = static_cast<char>(node.shared.holding);
  return k;
}

int heuristic(const World& world, const Episode& e, const GoalModel& goal) {
  int best = -1;
  std::vector<int> cost(static_cast<size_t>(world.n()));
  for (const auto& option : goal.options()) {
    std::fill(cost.begin(), cost.end(), 0);
    for (const Literal& l : option) {
      if (e.literal(l)) continue;
      int who = l.a, need = 1;
      if (is_kinematic(l.predicate)) {
        if (!test(world.graspable, l.a) && l.b >= 0 && test(world.graspable, l.b)) who = l.b;
        need = e.state().holding == who ? 1 : 2;
      }
      auto& c = cost[static_cast<size_t>(who)];
      c = std::max(c, need);
    }
    int h = 0;
    for (int c : cost) h += c;
    if (best < 0 || h < best) best = h;
  }
  return std::max(best, 0);
}

}  // namespace

PlanResult plan(const World& world, uint64_t seed, const PlanOptions& options) {
  PlanResult out;
  SymbolicKinematics kin(world, SymbolicConfig{1.0, 1.0});
  Episode e(world, kin);
  GoalModel goal(world.activity(), RewardOption::First);
  e.reset(seed);
  const int n = world.n();

  std::vector<Node> nodes;
  std::unordered_map<std::string, int32_t> best_g;  // key -> node index with the smallest g
  using Entry = std::tuple<int32_t, int32_t, int32_t>;  // f, -g, node
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  auto h_of = [&] { return options.breadth_first ? 0 : heuristic(world, e, goal); };

  nodes.push_back(Node{kin.state(), e.state(), -1, {}, 0});
  best_g.emplace(key_of(nodes[0], n), 0);
  open.emplace(h_of(), 0, 0);
  std::string feedback;
  const auto& act = world.action_objects();
  while (!open.empty()) {
    const int32_t id = std::get<2>(open.top());
    open.pop();
    const Node node = nodes[static_cast<size_t>(id)];
    if (best_g[key_of(node, n)] != id) continue;  // a shorter path to this state came later
    kin.set_state(node.kin);
    e.restore(node.shared);
    if (goal.holds(e)) {
      out.found = true;
      for (int32_t i = id; nodes[static_cast<size_t>(i)].parent >= 0;
           i = nodes[static_cast<size_t>(i)].parent)
        out.actions.push_back(nodes[static_cast<size_t>(i)].action);
      std::reverse(out.actions.begin(), out.actions.end());
      return out;
    }
    if (++out.expanded > options.max_expansions) {
      out.reason = "gave up after " + std::to_string(options.max_expansions) + " states";
      return out;
    }
    const ActionSets can = e.executable();
    for (int p = 0; p < kNumPrimitives; ++p) {
      for (size_t j = 0; j < act.size(); ++j) {
        if (!test(can[static_cast<size_t>(p)], act[j])) continue;
        kin.set_state(node.kin);
        e.restore(node.shared);
        e.apply(Primitive(p), act[j], feedback);
        Node child{kin.state(), e.state(), id, Action{p, static_cast<int32_t>(j)}, node.g + 1};
        std::string key = key_of(child, n);
        auto it = best_g.find(key);
        if (it != best_g.end() && nodes[static_cast<size_t>(it->second)].g <= child.g) continue;
        const int32_t cid = static_cast<int32_t>(nodes.size());
        const int h = h_of();
        nodes.push_back(child);
        if (it != best_g.end()) {
          it->second = cid;
        } else {
          best_g.emplace(std::move(key), cid);
        }
        open.emplace(child.g + h, -child.g, cid);
      }
    }
  }
  out.reason = "no sequence of primitives reaches the goal";
  return out;
}

}  // namespace lithe::world
