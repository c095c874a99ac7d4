#include "lithe/world/planner.h"

#include <algorithm>
#include <chrono>
#include <cstring>
#include <deque>
#include <queue>
#include <sstream>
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
  const int32_t* best = nullptr;  // its state's entry in the search's map: the node with least g
};

// The bytes that identify a state: the first n resting places, the robot, the unary states
// and the hand.
std::string key_of(const SymbolicState& kin, const SharedState& shared, int n) {
  std::string k;
  k.resize(static_cast<size_t>(n) * sizeof(Resting) + 2 + sizeof(shared.unary) + 1);
  char* p = k.data();
  for (int i = 0; i < n; ++i, p += sizeof(Resting))
    std::memcpy(p, &kin.rest[static_cast<size_t>(i)], sizeof(Resting));
  *p++ = static_cast<char>(kin.robot_at);
  *p++ = static_cast<char>(kin.robot_room);
  std::memcpy(p, shared.unary.data(), sizeof(shared.unary));
  p += sizeof(shared.unary);
  *p = static_cast<char>(shared.holding);
  return k;
}

// A lower bound on the actions left (see planner.h), evaluated on the episode's state. The
// distinct literals of all options are evaluated once per state.
class Guide {
 public:
  Guide(const World& world, const std::vector<std::vector<Literal>>& options) : world_(world) {
    for (const auto& option : options) {
      std::vector<uint32_t> ids;
      for (const Literal& l : option) {
        auto it = std::find(literals_.begin(), literals_.end(), l);
        ids.push_back(static_cast<uint32_t>(it - literals_.begin()));
        if (it == literals_.end()) literals_.push_back(l);
      }
      options_.push_back(std::move(ids));
    }
    needs_.resize(literals_.size());
  }

  int operator()(const Episode& e) {
    const int holding = e.state().holding;
    const Bits closed = world_.openable & ~e.state().unary[static_cast<size_t>(Predicate::Open)];
    // What each unsatisfied literal needs, once per state.
    for (size_t i = 0; i < literals_.size(); ++i) {
      Need& n = needs_[i];
      n = Need{};
      const Literal& l = literals_[i];
      if (e.literal(l)) continue;
      n.who = static_cast<int8_t>(l.a);
      n.actions = 1;
      switch (l.predicate) {
        case Predicate::Dusty:
        case Predicate::Stained:
          n.cleaner = true;
          break;
        case Predicate::Sliced:
          n.slicer = true;
          break;
        case Predicate::Soaked:
          n.actions = holding == l.a ? 1 : 2;
          break;
        default:
          if (!is_kinematic(l.predicate)) break;
          if (!test(world_.graspable, l.a) && l.b >= 0 && test(world_.graspable, l.b))
            n.who = static_cast<int8_t>(l.b);
          n.actions = holding == n.who ? 1 : 2;
          if (l.predicate == Predicate::Inside && (l.negations & 1) == 0 && l.b >= 0 &&
              test(closed, l.b))
            n.opens = bit(l.b);
      }
    }
    const bool holds_cleaner = holding >= 0 && test(world_.cleaning_tools, holding);
    const bool holds_slicer = holding >= 0 && test(world_.slicers, holding);
    int best = -1;
    for (const auto& ids : options_) {
      ++stamp_;
      Bits to_open = 0;
      bool cleaner = false, slicer = false;
      int h = 0;
      for (uint32_t id : ids) {
        const Need& n = needs_[id];
        if (n.actions == 0) continue;
        to_open |= n.opens;
        cleaner = cleaner || n.cleaner;
        slicer = slicer || n.slicer;
        // Per object, the largest need counts once.
        auto& seen = seen_[static_cast<size_t>(n.who)];
        auto& cost = cost_[static_cast<size_t>(n.who)];
        if (seen != stamp_) {
          seen = stamp_;
          cost = 0;
        }
        if (n.actions > cost) {
          h += n.actions - cost;
          cost = n.actions;
        }
      }
      h += __builtin_popcountll(to_open) + (cleaner && !holds_cleaner) + (slicer && !holds_slicer);
      if (best < 0 || h < best) best = h;
    }
    return std::max(best, 0);
  }

 private:
  const World& world_;
  std::vector<Literal> literals_;
  std::vector<std::vector<uint32_t>> options_;
  struct Need {
    int8_t who = 0;
    uint8_t actions = 0;  // 0: the literal holds
    bool cleaner = false, slicer = false;
    Bits opens = 0;
  };
  std::vector<Need> needs_;
  std::array<uint32_t, kMaxObjects> seen_{};
  std::array<uint8_t, kMaxObjects> cost_{};
  uint32_t stamp_ = 0;
};

// What one search aims for and how long it may take.
struct Target {
  bool full_reward = false;  // the reward's counted option must hold too
  std::chrono::steady_clock::time_point deadline = std::chrono::steady_clock::time_point::max();
};

// The options the reward counts (docs/world.md "Reward"): option 0 for `first`, all for `best`.
std::vector<std::vector<Literal>> counted_options(const World& world) {
  const auto& all = world.activity().options;
  if (world.config().reward_option == RewardOption::Best || all.empty()) return all;
  return {all[0]};
}

}  // namespace

static PlanResult search(const World& world, uint64_t seed, const PlanOptions& options,
                         const Target& target) {
  PlanResult out;
  out.optimal = options.weight == 1 || options.breadth_first;
  SymbolicKinematics kin(world, SymbolicConfig{1.0, 1.0});
  Episode e(world, kin);
  GoalModel goal(world.activity(), world.config().reward_option, world.config().pairs);
  e.reset(seed);
  auto reached = [&] {
    if (!goal.holds(e)) return false;
    const GoalModel::Progress p = goal.progress(e);
    return !target.full_reward || p.satisfied == p.total;
  };
  const int n = world.n();

  // A deque: nodes stay where they are as it grows, so a node is used in place while its
  // children are added. Map entries stay put too (Node::best points at its state's).
  std::deque<Node> nodes;
  std::unordered_map<std::string, int32_t> best_g;      // key -> node index with the smallest g
  using Entry = std::tuple<int32_t, int32_t, int32_t>;  // f, -g, node
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  Guide guide(world, target.full_reward ? counted_options(world) : goal.options());
  auto h_of = [&] { return options.breadth_first ? 0 : options.weight * guide(e); };

  nodes.push_back(Node{kin.state(),
                       e.state(),
                       -1,
                       {},
                       0,
                       &best_g.emplace(key_of(kin.state(), e.state(), n), 0).first->second});
  open.emplace(h_of(), 0, 0);
  std::string feedback;
  const auto& act = world.action_objects();
  while (!open.empty()) {
    const int32_t id = std::get<2>(open.top());
    open.pop();
    const Node& node = nodes[static_cast<size_t>(id)];
    if (*node.best != id) continue;  // a shorter path to this state came later
    kin.set_state(node.kin);
    e.restore(node.shared);
    if (reached()) {
      out.found = true;
      out.full_reward = target.full_reward;
      for (int32_t i = id; nodes[static_cast<size_t>(i)].parent >= 0;
           i = nodes[static_cast<size_t>(i)].parent)
        out.actions.push_back(nodes[static_cast<size_t>(i)].action);
      std::reverse(out.actions.begin(), out.actions.end());
      return out;
    }
    if (++out.expanded > options.max_expansions) {
      out.reason = "gave up after " + std::to_string(options.max_expansions) + " states";
      out.out_of_budget = true;
      return out;
    }
    if ((out.expanded & 1023) == 1 && std::chrono::steady_clock::now() > target.deadline) {
      std::ostringstream why;
      why << "gave up after " << options.max_seconds << " s (" << out.expanded << " states)";
      out.reason = why.str();
      out.out_of_budget = true;
      return out;
    }
    const ActionSets can = e.executable();
    for (int p = 0; p < kNumPrimitives; ++p) {
      for (size_t j = 0; j < act.size(); ++j) {
        if (!test(can[static_cast<size_t>(p)], act[j])) continue;
        kin.set_state(node.kin);
        e.restore(node.shared);
        e.apply(Primitive(p), act[j], feedback);
        const int32_t g = node.g + 1;
        std::string key = key_of(kin.state(), e.state(), n);
        auto it = best_g.find(key);
        if (it != best_g.end() && nodes[static_cast<size_t>(it->second)].g <= g) continue;
        const int32_t cid = static_cast<int32_t>(nodes.size());
        const int h = h_of();
        if (it != best_g.end()) {
          it->second = cid;
        } else {
          it = best_g.emplace(std::move(key), cid).first;
        }
        nodes.push_back(
            Node{kin.state(), e.state(), id, Action{p, static_cast<int32_t>(j)}, g, &it->second});
        open.emplace(g + h, -g, cid);
      }
    }
  }
  out.reason = "no sequence of primitives reaches the goal";
  return out;
}

// A* for `target`, then the weighted search when A* ran out of states; both count against
// `options.max_expansions` together.
static PlanResult search_with_fallback(const World& world, uint64_t seed,
                                       const PlanOptions& options, const Target& target) {
  PlanResult first = search(world, seed, options, target);
  const bool timed_out = first.out_of_budget && first.expanded <= options.max_expansions;
  if (first.found || !first.out_of_budget || timed_out || options.breadth_first ||
      options.weight > 1)
    return first;
  PlanOptions greedy = options;
  greedy.weight = kFallbackWeight;
  PlanResult second = search(world, seed, greedy, target);
  second.expanded += first.expanded;
  if (!second.found) second.reason = first.reason + ", and so did the weighted search";
  return second;
}

// Why no grounding the reward counts can be satisfied, when the world says so at once.
static std::string reward_unreachable(const World& world) {
  std::string why;
  for (const auto& option : counted_options(world)) {
    const auto lits = world.unreachable_literals(option);
    if (lits.empty()) return "";
    if (why.empty())
      for (const auto& l : lits) why += (why.empty() ? "" : "; ") + l;
  }
  return why;
}

PlanResult plan(const World& world, uint64_t seed, const PlanOptions& options) {
  if (std::string why = world.unsolvable_reason(); !why.empty()) {
    PlanResult out;
    out.reason = kUnsolvable + why;
    return out;
  }
  Target target;
  if (options.max_seconds > 0)
    target.deadline = std::chrono::steady_clock::now() +
                      std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                          std::chrono::duration<double>(options.max_seconds));
  const char* counted = world.config().reward_option == RewardOption::Best
                            ? "any ground goal option the reward counts (reward_option best)"
                            : "ground goal option 0, the one the reward counts (reward_option "
                              "first)";
  std::string reward_reason;
  if (options.full_reward) {
    reward_reason = reward_unreachable(world);
    if (reward_reason.empty()) {
      target.full_reward = true;
      PlanResult rewarded = search_with_fallback(world, seed, options, target);
      if (rewarded.found) return rewarded;
      reward_reason = rewarded.out_of_budget ? "no plan satisfying " + std::string(counted) +
                                                   " within the budget (" + rewarded.reason + ")"
                                             : "no sequence of primitives satisfies " +
                                                   std::string(counted) + " together with the goal";
    } else {
      reward_reason = std::string(counted) + " cannot be satisfied: " + reward_reason;
    }
  }
  target.full_reward = false;
  PlanResult goal_only = search_with_fallback(world, seed, options, target);
  goal_only.reward_reason = reward_reason;
  return goal_only;
}

namespace {
std::string failure_code_of(const Info& info) {
  const std::string prefix = "failure/";
  for (const Metric& m : info.metrics)
    if (m.key.rfind(prefix, 0) == 0) return m.key.substr(prefix.size());
  return "unknown";
}

bool in_hand(const StepResult& r, int32_t object) {
  for (const Fact& f : r.observation.facts)
    if (f.predicate == Predicate::InHandOfRobot && f.a == object) return true;
  return false;
}
}  // namespace

Action PlanFollower::current() const {
  return regrasp_ >= 0 ? Action{static_cast<int32_t>(Primitive::Grasp), regrasp_} : (*plan_)[next_];
}

std::optional<Action> PlanFollower::next(const StepResult& last) {
  if (started_) {
    if (!last.info.action_executable) {
      diverged_ = true;
      return std::nullopt;
    }
    const Action a = current();
    const auto p = Primitive(a.primitive);
    const bool place = p == Primitive::PlaceOnTop || p == Primitive::PlaceInside;
    if (last.info.action_succeeded) {
      if (regrasp_ >= 0) {
        regrasp_ = -1;
      } else {
        ++next_;
      }
      if (p == Primitive::Grasp) held_ = a.object;
      if (place) held_ = -1;
    } else {
      ++failures_;
      if (place && !in_hand(last, held_)) {
        regrasp_ = held_;
        held_ = -1;
      }
    }
  }
  started_ = true;
  if (regrasp_ < 0 && next_ >= plan_->size()) return std::nullopt;
  return current();
}

Execution execute(Simulator& sim, uint64_t seed, const std::vector<Action>& plan) {
  Execution out;
  constexpr uint32_t kParts = kObsFacts;
  const StepResult* r = &sim.reset(seed, {}, kParts);
  PlanFollower follow(plan);
  for (;;) {
    const std::optional<Action> a = follow.next(*r);
    if (!a || r->terminated || r->truncated) break;
    r = &sim.step(*a, kParts);
    out.actions.push_back(*a);
    out.reward += r->reward;
    if (!r->info.action_executable || !r->info.action_succeeded)
      out.failed.push_back({out.actions.size(), *a, failure_code_of(r->info), r->info.feedback});
  }
  out.failures = follow.failures();
  out.diverged = follow.diverged();
  out.success = r->info.success;
  out.truncated = r->truncated;
  return out;
}

}  // namespace lithe::world
