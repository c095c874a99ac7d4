// Why a primitive was not executable or did not have its effect, as data (docs/world.md "Why
// an action failed"). Every step that fails carries one reason: its code in the step's
// metrics (`failure/<code>` = 1) and its sentence in info.feedback.
#ifndef LITHE_WORLD_FAILURE_H_
#define LITHE_WORLD_FAILURE_H_

#include <cstdint>
#include <string>

namespace lithe::world {

enum class Failure : uint8_t {
  None,
  // Preconditions (the action is not executable; nothing changes).
  AlreadyInHand,    // grasp: it is already in the hand
  HandFull,         // grasp: the hand already holds something
  Floor,            // grasp: it is a floor
  FixedFurniture,   // grasp: it is fixed furniture
  TooHeavy,         // grasp: heavier than grasp_max_mass
  TooLarge,         // grasp: larger than grasp_max_size
  Enclosed,         // any: it is inside a closed container
  HandEmpty,        // place: nothing in the hand
  TargetInHand,     // place: the target is the object in the hand
  TargetCarried,    // place: the target rests on or in the object in the hand
  NotASurface,      // place on top: the target is not a surface
  NotAContainer,    // place inside: the target is neither a container nor has space beneath
  TooBigToFit,      // place inside: the held object does not fit inside or beneath it
  ContainerClosed,  // place inside: the container is closed
  NotOpenable,      // open / close: it has no doors or lid
  NoSwitch,         // toggle: it has no switch
  AlreadyOpen,
  AlreadyClosed,
  AlreadyOn,
  AlreadyOff,
  // Physics (executed, but without the intended effect).
  Slipped,  // grasp: the hand closed on nothing
  Blocked,  // grasp: no approach from above or from the robot's side
  Fell,     // place: the object left the hand and fell to the floor
  SlidOff,  // place: it left the hand but came to rest elsewhere, not on the floor
  // Sampling (executed; the object stays in the hand).
  NoFreeSpot,  // place: no collision-free pose on or in the target
};

constexpr int kNumFailures = static_cast<int>(Failure::NoFreeSpot) + 1;

// "hand_empty": the code as it appears in metrics and JSON.
const char* failure_code(Failure f);
// "precondition", "physics" or "sampling"; "" for None.
const char* failure_kind(Failure f);
// "failure/hand_empty": the step metric's key.
const std::string& failure_metric(Failure f);

}  // namespace lithe::world

#endif  // LITHE_WORLD_FAILURE_H_
