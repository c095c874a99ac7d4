/* lithe SDK: the binary contract between the lithe host and its plugins.
 *
 * Everything that crosses a plugin library boundary is declared here, in C: plain structs,
 * integers, borrowed string views and tables of function pointers. No C++ type, exception or
 * allocator crosses the boundary, so a plugin built with another compiler or standard library
 * still loads. Plugin authors do not write against this header directly: they implement the
 * C++ interfaces in simulator.h, activity.h, encoder.h and learner.h and register them with a
 * macro from plugin.h, which generates the C side.
 *
 * Rules that hold for every function below (see docs/abi.md):
 *  - Every fallible function returns LITHE_OK (0) or a nonzero lithe_status. On failure it has
 *    first called err.report exactly once with a human-readable message.
 *  - Pointers in returned structs are borrowed. They stay valid until the next call on the same
 *    instance (or, for descriptors, while the library is loaded). Callers copy what they keep.
 *  - Strings are UTF-8. lithe_str is a view: data need not be NUL-terminated.
 *
 * Versioning: LITHE_SDK_ABI_VERSION alone decides compatibility, and must match exactly. It
 * increases whenever any struct layout or function signature here changes (adding a field
 * included), so no struct grows within a version and no struct_size is needed for growth.
 * The size fields that some structs carry (descriptor_size, api_size and the struct_size of
 * the api tables, lithe_activity_desc, lithe_spaces and lithe_episode_summary) are a
 * consistency check only: the receiver refuses any size other than its own, naming both, which
 * catches a plugin built with edited or mismatched headers under the right version number.
 * The host refuses a plugin whose version, descriptor size or alignment differ. docs/abi.md.
 */
#ifndef LITHE_SDK_ABI_H_
#define LITHE_SDK_ABI_H_

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define LITHE_SDK_ABI_VERSION 3u

/* The one symbol every plugin library exports. */
#define LITHE_PLUGIN_ENTRY_SYMBOL "lithe_plugin_entry"

#if defined(_WIN32)
#define LITHE_EXPORT __declspec(dllexport)
#else
#define LITHE_EXPORT __attribute__((visibility("default")))
#endif

typedef int32_t lithe_status;
#define LITHE_OK 0
#define LITHE_ERROR_INVALID_ARGUMENT 1 /* bad parameter, action or input */
#define LITHE_ERROR_STATE 2            /* call not allowed now, e.g. step before reset */
#define LITHE_ERROR_RUNTIME 3          /* the plugin failed while doing its work */
#define LITHE_ERROR_UNSUPPORTED 4      /* optional capability not provided */

typedef enum lithe_kind {
  LITHE_KIND_SIMULATOR = 1,
  LITHE_KIND_ACTIVITY = 2,
  LITHE_KIND_ENCODER = 3,
  LITHE_KIND_LEARNER = 4
} lithe_kind;

/* A borrowed UTF-8 string view. */
typedef struct lithe_str {
  const char* data;
  uint64_t size;
} lithe_str;

/* Where a callee reports why it failed. report is called at most once per failed call. */
typedef struct lithe_error_sink {
  void* ctx;
  void (*report)(void* ctx, lithe_status code, const char* message, uint64_t size);
} lithe_error_sink;

/* Where a callee pushes a variable-length list of strings (copied by the receiver). */
typedef struct lithe_string_sink {
  void* ctx;
  void (*push)(void* ctx, const char* text, uint64_t size);
} lithe_string_sink;

/* A named number: extra per-step or per-episode measurements, SB3-style keys. */
typedef struct lithe_metric {
  const char* key;
  double value;
} lithe_metric;

/* ---------------------------------------------------------------------------------------- */
/* Parameters: every plugin declares a typed specification; the host validates user values   */
/* against it and passes every declared parameter (defaults filled in) to the factory.        */

typedef enum lithe_param_type {
  LITHE_PARAM_BOOL = 1,
  LITHE_PARAM_INT = 2,
  LITHE_PARAM_FLOAT = 3,
  LITHE_PARAM_STRING = 4,
  LITHE_PARAM_INT_LIST = 5,
  LITHE_PARAM_FLOAT_LIST = 6,
  LITHE_PARAM_STRING_LIST = 7
} lithe_param_type;

/* A tagged value. Only the members that match type are meaningful. */
typedef struct lithe_value {
  uint32_t type;            /* lithe_param_type */
  int32_t boolean;          /* BOOL */
  int64_t integer;          /* INT */
  double real;              /* FLOAT */
  lithe_str string;         /* STRING */
  const int64_t* ints;      /* INT_LIST */
  const double* reals;      /* FLOAT_LIST */
  const lithe_str* strings; /* STRING_LIST */
  uint64_t count;           /* length of the list member */
} lithe_value;

/* lithe_param_spec.flags bits. */
#define LITHE_PARAM_ALLOW_NONFINITE 1u /* FLOAT / FLOAT_LIST: .inf, -.inf and .nan accepted */

typedef struct lithe_param_spec {
  const char* name; /* snake_case key */
  uint32_t type;    /* lithe_param_type */
  uint32_t flags;   /* LITHE_PARAM_* bits */
  const char* doc;  /* one sentence: what it does, its unit */
  lithe_value default_value;
  const lithe_str* choices; /* STRING / STRING_LIST: allowed values; NULL = any */
  uint64_t n_choices;
  int32_t has_min, has_max; /* INT / FLOAT (and their lists): inclusive bounds */
  double min, max;
} lithe_param_spec;

typedef struct lithe_param {
  lithe_str name;
  lithe_value value;
} lithe_param;

typedef struct lithe_params {
  const lithe_param* items;
  uint64_t count;
} lithe_params;

/* ---------------------------------------------------------------------------------------- */
/* The plugin descriptor: the plain data the entry function returns.                          */

typedef struct lithe_plugin_descriptor {
  uint32_t abi_version;      /* LITHE_SDK_ABI_VERSION the plugin was built with */
  uint32_t descriptor_size;  /* sizeof(lithe_plugin_descriptor) as the plugin saw it */
  uint32_t descriptor_align; /* alignof(lithe_plugin_descriptor) as the plugin saw it */
  uint32_t kind;             /* lithe_kind */
  const char* short_name;    /* snake_case registry key, e.g. "symbolic" */
  const char* long_name;     /* e.g. "Symbolic household world" */
  const char* version;       /* the plugin's own version, e.g. "1.0.0" */
  const char* description;   /* one line */
  const lithe_param_spec* params;
  uint64_t n_params;
  const void* api;   /* points to lithe_<kind>_api */
  uint64_t api_size; /* sizeof that api struct as the plugin saw it */
  /* Learners: the options init_from accepts, checked as params are (none for other kinds). */
  const lithe_param_spec* init_from_options;
  uint64_t n_init_from_options;
} lithe_plugin_descriptor;

typedef const lithe_plugin_descriptor* (*lithe_plugin_entry_fn)(void);

/* ---------------------------------------------------------------------------------------- */
/* Activities: objects, initial literals, goal formula, ground goal options and texts.        */

/* Predicates known to lithe. Ids are stable across ABI versions (new ones are appended). */
typedef enum lithe_predicate {
  LITHE_PRED_INSIDE = 0,
  LITHE_PRED_NEXTTO = 1,
  LITHE_PRED_ONTOP = 2,
  LITHE_PRED_UNDER = 3,
  LITHE_PRED_ONFLOOR = 4,
  LITHE_PRED_TOUCHING = 5,
  LITHE_PRED_INROOM = 6, /* b is a room index, not an object */
  LITHE_PRED_OPEN = 7,
  LITHE_PRED_TOGGLED_ON = 8,
  LITHE_PRED_DUSTY = 9,
  LITHE_PRED_STAINED = 10,
  LITHE_PRED_SOAKED = 11,
  LITHE_PRED_COOKED = 12,
  LITHE_PRED_FROZEN = 13,
  LITHE_PRED_SLICED = 14,
  LITHE_PRED_BURNT = 15,
  LITHE_PRED_BROKEN = 16,
  LITHE_PRED_PERISHED = 17,
  LITHE_PRED_SCREWED = 18,
  LITHE_PRED_TIMESET = 19,
  /* Robot relations: state facts only, never in BDDL. a is the object, b is -1. */
  LITHE_PRED_IN_REACH_OF_ROBOT = 20,
  LITHE_PRED_IN_SAME_ROOM_AS_ROBOT = 21,
  LITHE_PRED_IN_FOV_OF_ROBOT = 22,
  LITHE_PRED_IN_HAND_OF_ROBOT = 23,
  LITHE_PRED_COUNT = 24
} lithe_predicate;

/* Object abilities from the BEHAVIOR taxonomy, as bits of lithe_object_desc.abilities. */
typedef enum lithe_ability {
  LITHE_ABILITY_BREAKABLE = 1ull << 0,
  LITHE_ABILITY_BURNABLE = 1ull << 1,
  LITHE_ABILITY_CLEANING_TOOL = 1ull << 2,
  LITHE_ABILITY_COLD_SOURCE = 1ull << 3,
  LITHE_ABILITY_COOKABLE = 1ull << 4,
  LITHE_ABILITY_DUSTYABLE = 1ull << 5,
  LITHE_ABILITY_FREEZABLE = 1ull << 6,
  LITHE_ABILITY_HEAT_SOURCE = 1ull << 7,
  LITHE_ABILITY_LIQUID = 1ull << 8,
  LITHE_ABILITY_OPENABLE = 1ull << 9,
  LITHE_ABILITY_PERISHABLE = 1ull << 10,
  LITHE_ABILITY_SCREWABLE = 1ull << 11,
  LITHE_ABILITY_SLICEABLE = 1ull << 12,
  LITHE_ABILITY_SLICER = 1ull << 13,
  LITHE_ABILITY_SOAKABLE = 1ull << 14,
  LITHE_ABILITY_STAINABLE = 1ull << 15,
  LITHE_ABILITY_TIME_SETABLE = 1ull << 16,
  LITHE_ABILITY_TOGGLEABLE = 1ull << 17,
  LITHE_ABILITY_WATER_SOURCE = 1ull << 18,
  LITHE_ABILITY_COUNT = 19
} lithe_ability;

typedef struct lithe_object_desc {
  const char* name;         /* BDDL instance name, e.g. "cabinet.n.01_1" */
  const char* category;     /* WordNet synset, e.g. "cabinet.n.01" */
  const char* display_name; /* readable, e.g. "cabinet_1" */
  int32_t room;             /* index into lithe_activity_desc.rooms for inroom-anchored
                               (fixed) objects, -1 for movable ones */
  int32_t reserved;
  uint64_t abilities; /* lithe_ability bits */
} lithe_object_desc;

/* A ground literal: predicate(a[, b]) under `negations` nots. b = -1 for unary predicates;
 * for LITHE_PRED_INROOM b indexes rooms. */
typedef struct lithe_literal {
  int32_t predicate;
  int32_t a;
  int32_t b;
  int32_t negations;
} lithe_literal;

typedef enum lithe_op {
  LITHE_OP_ATOM = 0,
  LITHE_OP_AND = 1,
  LITHE_OP_OR = 2,
  LITHE_OP_NOT = 3,
  LITHE_OP_IMPLY = 4,
  LITHE_OP_FORALL = 5,
  LITHE_OP_EXISTS = 6,
  LITHE_OP_FORN = 7,
  LITHE_OP_FORPAIRS = 8,
  LITHE_OP_FORNPAIRS = 9
} lithe_op;

/* One node of a goal formula, stored in preorder: a node's n_children subtrees follow it.
 * Atom arguments: >= 0 is an object index, < 0 is bound variable -(id + 1).
 * Quantifiers bind var[0] (and var[1] for the pair forms) over category[0] (and [1]). */
typedef struct lithe_formula_node {
  int32_t op; /* lithe_op */
  int32_t n_children;
  int32_t predicate; /* ATOM */
  int32_t arity;     /* ATOM: 1 or 2 */
  int32_t arg[2];    /* ATOM */
  int32_t var[2];    /* quantifiers */
  const char* category[2];
  int32_t count;         /* FORN, FORNPAIRS */
  uint32_t line, column; /* source location, 0 if none */
} lithe_formula_node;

typedef struct lithe_option {
  const lithe_literal* literals;
  uint64_t count;
} lithe_option;

/* Roles of a category in the household world (bits of lithe_category_desc.roles). */
#define LITHE_ROLE_SURFACE 1u     /* things can rest on top of it */
#define LITHE_ROLE_CONTAINER 2u   /* a cavity with an opening */
#define LITHE_ROLE_UNDER_SPACE 4u /* stands on legs: things can be put beneath it */
#define LITHE_ROLE_FLOOR 8u       /* a room floor */
#define LITHE_ROLE_AGENT 16u      /* the robot */

/* Where a heat or cold source acts on objects. */
typedef enum lithe_source_zone {
  LITHE_SOURCE_NONE = 0,
  LITHE_SOURCE_INSIDE = 1,
  LITHE_SOURCE_ONTOP = 2
} lithe_source_zone;

/* An object category an activity introduces, with the fields of lithe's category table
 * (docs/world.md). Simulators merge these over their table for this activity. */
typedef struct lithe_category_desc {
  const char* name;  /* WordNet-style synset, e.g. "watering_can.n.01" */
  double size[3];    /* upright bounding box x, y, z in metres */
  double mass;       /* kg */
  uint32_t roles;    /* LITHE_ROLE_* bits */
  int32_t source;    /* lithe_source_zone */
  const char* shape; /* the Simbody backend's body, "" for none */
} lithe_category_desc;

typedef struct lithe_activity_desc {
  uint32_t struct_size; /* sizeof as the maker saw it; the receiver refuses another */
  uint32_t reserved;
  const char* name;         /* e.g. "storing_food" */
  const char* problem_name; /* e.g. "storing_food_0" */
  const char* source;       /* file path or "plugin:<short_name>" */
  const char* version;      /* bump when objects, init or goal change */
  const lithe_object_desc* objects;
  uint64_t n_objects;
  const lithe_str* rooms; /* room types, e.g. "kitchen" */
  uint64_t n_rooms;
  const lithe_literal* init;
  uint64_t n_init;
  const lithe_formula_node* goal; /* preorder; root is the whole goal */
  uint64_t n_goal_nodes;
  const lithe_str* variables; /* names of bound variables, indexed by id */
  uint64_t n_variables;
  /* Optional: ground goal options and texts. If n_options is 0 or a text is empty, the host
   * computes them with lithe's upstream-exact bddl semantics before any simulator sees them. */
  const lithe_option* options;
  uint64_t n_options;
  lithe_str goal_text;
  lithe_str init_text;
  lithe_str description_text;
  /* Categories the activity introduces (ABI 2); may also override built-in entries. */
  const lithe_category_desc* categories;
  uint64_t n_categories;
} lithe_activity_desc;

typedef struct lithe_activity lithe_activity; /* opaque instance */

typedef struct lithe_activity_api {
  uint32_t struct_size; /* sizeof as the maker saw it; the receiver refuses another */
  uint32_t reserved;
  /* Names of the activities this plugin serves under these parameters (the "activity" param
   * picks one of them in create). */
  lithe_status (*list)(const lithe_params* params, lithe_string_sink names, lithe_error_sink err);
  lithe_status (*create)(const lithe_params* params, lithe_activity** out, lithe_error_sink err);
  void (*destroy)(lithe_activity* self);
  /* The description stays valid while the instance lives. */
  lithe_status (*describe)(lithe_activity* self, const lithe_activity_desc** out,
                           lithe_error_sink err);
} lithe_activity_api;

/* ---------------------------------------------------------------------------------------- */
/* Simulators: Gymnasium's reset/step contract over (primitive, object) actions.              */

typedef enum lithe_primitive {
  LITHE_PRIM_GRASP = 0,
  LITHE_PRIM_TOGGLE_ON = 1,
  LITHE_PRIM_TOGGLE_OFF = 2,
  LITHE_PRIM_OPEN = 3,
  LITHE_PRIM_CLOSE = 4,
  LITHE_PRIM_PLACE_INSIDE = 5,
  LITHE_PRIM_PLACE_ON_TOP = 6,
  LITHE_PRIM_COUNT = 7
} lithe_primitive;

/* Which observation parts the caller wants computed (bits). Skipping text is what makes
 * millions of steps per second possible. */
#define LITHE_OBS_TEXT 1u
#define LITHE_OBS_FACTS 2u
#define LITHE_OBS_MASK 4u
#define LITHE_OBS_ALL 7u

/* Auto-reset: lithe simulators never reset themselves. After terminated or truncated, the
 * next call must be reset; step returns LITHE_ERROR_STATE otherwise. */
#define LITHE_AUTORESET_DISABLED 0u

typedef struct lithe_action {
  int32_t primitive; /* lithe_primitive */
  int32_t object;    /* index into the simulator's action objects */
} lithe_action;

/* A true relation in the current state: predicate(a[, b]), a and b action-object indices. */
typedef struct lithe_fact {
  int32_t predicate;
  int32_t a;
  int32_t b;
} lithe_fact;

typedef struct lithe_spaces {
  uint32_t struct_size;    /* sizeof as the maker saw it; the receiver refuses another */
  uint32_t autoreset_mode; /* LITHE_AUTORESET_* */
  int32_t n_primitives;
  int32_t n_objects; /* action objects: the activity's objects minus the agent */
  const lithe_str* primitive_names;
  const lithe_str* object_names;  /* readable names used in texts */
  const int32_t* activity_object; /* action object -> index in the activity's objects */
  int32_t max_episode_steps;
  int32_t reserved;
} lithe_spaces;

typedef struct lithe_observation {
  lithe_str state_text; /* empty unless LITHE_OBS_TEXT requested */
  lithe_str goal_text;  /* empty unless LITHE_OBS_TEXT requested */
  const lithe_fact* facts;
  uint64_t n_facts;
} lithe_observation;

typedef struct lithe_info {
  const uint8_t* action_mask; /* n_primitives * n_objects, index primitive * n_objects + object */
  uint64_t n_actions;
  int32_t action_executable; /* 1 if the last action's preconditions held (1 after reset) */
  int32_t action_succeeded;  /* 1 if it also had its intended effect */
  lithe_str feedback;        /* one line: what happened, or why not */
  int32_t subgoals_satisfied;
  int32_t subgoals_total;
  int32_t success; /* the full goal formula holds */
  int32_t episode_step;
  const lithe_metric* metrics;
  uint64_t n_metrics;
} lithe_info;

typedef struct lithe_step_result {
  lithe_observation observation;
  double reward;
  int32_t terminated;
  int32_t truncated;
  lithe_info info;
} lithe_step_result;

typedef struct lithe_simulator lithe_simulator; /* opaque instance */

typedef struct lithe_simulator_api {
  uint32_t struct_size; /* sizeof as the maker saw it; the receiver refuses another */
  uint32_t reserved;
  lithe_status (*create)(const lithe_params* params, const lithe_activity_desc* activity,
                         lithe_simulator** out, lithe_error_sink err);
  void (*destroy)(lithe_simulator* self);
  lithe_status (*spaces)(lithe_simulator* self, const lithe_spaces** out, lithe_error_sink err);
  lithe_status (*reset)(lithe_simulator* self, uint64_t seed, const lithe_params* options,
                        uint32_t obs_parts, const lithe_step_result** out, lithe_error_sink err);
  lithe_status (*step)(lithe_simulator* self, lithe_action action, uint32_t obs_parts,
                       const lithe_step_result** out, lithe_error_sink err);
} lithe_simulator_api;

/* ---------------------------------------------------------------------------------------- */
/* Encoders: text -> fixed-dimension float vectors.                                           */

typedef struct lithe_sparse_vector {
  const uint32_t* indices;
  const float* values;
  uint64_t count;
} lithe_sparse_vector;

typedef struct lithe_encoder lithe_encoder; /* opaque instance */

#define LITHE_ENCODER_SPARSE 1u    /* encode_sparse works */
#define LITHE_ENCODER_NEEDS_FIT 2u /* fit must be called on a corpus before encoding */

typedef struct lithe_encoder_api {
  uint32_t struct_size; /* sizeof as the maker saw it; the receiver refuses another */
  uint32_t reserved;
  lithe_status (*create)(const lithe_params* params, lithe_encoder** out, lithe_error_sink err);
  void (*destroy)(lithe_encoder* self);
  uint64_t (*dim)(lithe_encoder* self);
  /* Encode n texts into out[n * dim], row-major. */
  lithe_status (*encode)(lithe_encoder* self, const lithe_str* texts, uint64_t n, float* out,
                         lithe_error_sink err);
  /* LITHE_ENCODER_* bits this instance supports. */
  uint32_t (*capabilities)(lithe_encoder* self);
  /* One text as (index, value) pairs with increasing indices, valid until the next call.
   * LITHE_ERROR_UNSUPPORTED unless capabilities has LITHE_ENCODER_SPARSE. */
  lithe_status (*encode_sparse)(lithe_encoder* self, lithe_str text, lithe_sparse_vector* out,
                                lithe_error_sink err);
  /* Fit on a corpus (a vocabulary, IDF weights) before encoding, when capabilities has
   * LITHE_ENCODER_NEEDS_FIT; a no-op otherwise. */
  lithe_status (*fit)(lithe_encoder* self, const lithe_str* texts, uint64_t n,
                      lithe_error_sink err);
} lithe_encoder_api;

typedef struct lithe_encoder_ref {
  lithe_encoder* self;
  const lithe_encoder_api* api;
} lithe_encoder_ref;

/* ---------------------------------------------------------------------------------------- */
/* Learners: train on simulators made by the host, report episodes, save, load, transfer.    */

typedef struct lithe_simulator_ref {
  lithe_simulator* self;
  const lithe_simulator_api* api;
} lithe_simulator_ref;

/* The host makes simulator instances (same activity and parameters) on demand. A learner
 * makes as many as it runs in parallel and releases each one it made. */
typedef struct lithe_env_source {
  void* ctx;
  lithe_status (*make)(void* ctx, lithe_simulator_ref* out, lithe_error_sink err);
  void (*release)(void* ctx, lithe_simulator_ref sim);
} lithe_env_source;

typedef struct lithe_episode_summary {
  uint32_t struct_size; /* sizeof as the maker saw it; the receiver refuses another */
  int32_t env_index;
  uint64_t episode;     /* 0-based count of finished episodes in this training call */
  uint64_t total_steps; /* environment steps so far, all envs */
  double reward;        /* undiscounted return */
  int32_t length;
  int32_t success;
  int32_t truncated;
  int32_t invalid_actions;
  int32_t subgoals_satisfied;
  int32_t subgoals_total;
  const lithe_metric* metrics;
  uint64_t n_metrics;
} lithe_episode_summary;

typedef struct lithe_train_callbacks {
  void* ctx;
  /* Called after every finished episode; return nonzero to stop training. */
  int32_t (*on_episode)(void* ctx, const lithe_episode_summary* episode);
  /* Called after each update with namespaced metrics (train/approx_kl, ...); may be NULL. */
  void (*on_update)(void* ctx, const lithe_metric* metrics, uint64_t n);
} lithe_train_callbacks;

typedef struct lithe_budget {
  uint64_t max_steps;    /* 0 = no step limit */
  uint64_t max_episodes; /* 0 = no episode limit */
} lithe_budget;

typedef struct lithe_learner lithe_learner; /* opaque instance */

typedef struct lithe_learner_api {
  uint32_t struct_size; /* sizeof as the maker saw it; the receiver refuses another */
  uint32_t reserved;
  lithe_status (*create)(const lithe_params* params, lithe_learner** out, lithe_error_sink err);
  void (*destroy)(lithe_learner* self);
  /* Train until the budget is spent or a callback asks to stop. Calling train again
   * continues from where the last call ended. */
  lithe_status (*train)(lithe_learner* self, lithe_env_source envs, lithe_encoder_ref encoder,
                        lithe_budget budget, lithe_train_callbacks callbacks, lithe_error_sink err);
  /* Choose an action for an observation (mask from the step's info). */
  lithe_status (*act)(lithe_learner* self, const lithe_spaces* spaces, const lithe_observation* obs,
                      const lithe_info* info, lithe_encoder_ref encoder, int32_t deterministic,
                      lithe_action* out, lithe_error_sink err);
  lithe_status (*save)(lithe_learner* self, lithe_str path, lithe_error_sink err);
  lithe_status (*load)(lithe_learner* self, lithe_str path, lithe_error_sink err);
  /* Transfer: initialise from a policy saved by this learner kind, possibly trained on an
   * activity with another action space; options say what to copy or reset. */
  lithe_status (*init_from)(lithe_learner* self, lithe_str path, const lithe_params* options,
                            lithe_error_sink err);
} lithe_learner_api;

#ifdef __cplusplus
} /* extern "C" */
#endif

#endif /* LITHE_SDK_ABI_H_ */
