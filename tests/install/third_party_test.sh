#!/usr/bin/env bash
# What a third-party author does, from an installed lithe only: install everything into a
# scratch prefix, build the out-of-tree encoder, activity and learner examples with
# find_package(lithe), run their tests (the conformance suites in full: the activity's through
# the installed `lithe activity check`; the learner's with transfer, and a task it must learn),
# then run the installed lithe on them: solve a C++ activity and a BDDL one (--bddl), activity
# show, a spec validated and run from another folder, and a transfer study of the learner whose
# spec names its plugin folder (plugin_path).
set -euo pipefail
build=$1 source=$2 work=$3 cxx_flags=${4:-} exe_flags=${5:-} module_flags=${6:-}
rm -rf "$work"
mkdir -p "$work"
cmake --install "$build" --prefix "$work/prefix" >/dev/null
lithe="$work/prefix/bin/lithe"
for example in char_trigram_encoder watering_plants_activity qtable_learner; do
  cmake -S "$source/examples/$example" -B "$work/$example" -G Ninja \
    -DCMAKE_PREFIX_PATH="$work/prefix" -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_FLAGS="$cxx_flags" \
    -DCMAKE_EXE_LINKER_FLAGS="$exe_flags" -DCMAKE_MODULE_LINKER_FLAGS="$module_flags" >/dev/null
  cmake --build "$work/$example" >/dev/null
  ctest --test-dir "$work/$example" --output-on-failure
done
plugins="--plugin-path $work/char_trigram_encoder --plugin-path $work/watering_plants_activity"

# The C++ activity with its own categories, solved in both built-in simulators.
$lithe solve watering_plants $plugins --simulator symbolic | grep -q "goal reached: yes"
$lithe solve watering_plants $plugins --simulator simbody | grep -q "goal reached: yes"
$lithe activity show watering_plants $plugins | grep -q "watering_can_1"
# A program is not a plugin library, and says so.
if $lithe plugin info "$work/watering_plants_activity/watering_plants_test" 2>"$work/info.err"; then
  echo "plugin info accepted a program"; exit 1
fi
grep -q "is a program, not a plugin library" "$work/info.err"

# A BDDL activity in the author's folder, with the category it lacks in a categories file.
mkdir -p "$work/author/activities/filling_the_watering_can" "$work/author/specs"
cat >"$work/author/activities/filling_the_watering_can/problem0.bddl" <<'BDDL'
(define (problem filling_the_watering_can_0)
    (:domain igibson)
    (:objects
        watering_can.n.01_1 - watering_can.n.01
        sink.n.01_1 - sink.n.01
        countertop.n.01_1 - countertop.n.01
        floor.n.01_1 - floor.n.01
        agent.n.01_1 - agent.n.01
    )
    (:init
        (ontop watering_can.n.01_1 countertop.n.01_1)
        (inroom sink.n.01_1 kitchen)
        (inroom countertop.n.01_1 kitchen)
        (inroom floor.n.01_1 kitchen)
        (onfloor agent.n.01_1 floor.n.01_1)
    )
    (:goal
        (and
            (inside ?watering_can.n.01_1 ?sink.n.01_1)
        )
    )
)
BDDL
cat >"$work/author/categories.yaml" <<'YAML'
categories:
  watering_can.n.01: {size: [0.4, 0.15, 0.3], mass: 0.8, container: true, shape: open_box}
YAML
bddl="--bddl $work/author/activities"
# Without its category the command stops before running, naming what the entry needs.
if $lithe solve filling_the_watering_can $bddl 2>"$work/solve.err"; then
  echo "solve ran without the watering can's category"; exit 1
fi
grep -q "mass (kg)" "$work/solve.err"
$lithe solve filling_the_watering_can $bddl --param "categories=$work/author/categories.yaml" |
  grep -q "goal reached: yes"
# Or shipped with the activity, beside its problem0.bddl: the full check in the physical world.
cp "$work/author/categories.yaml" "$work/author/activities/filling_the_watering_can/"
$lithe activity check filling_the_watering_can $bddl --simulator simbody | tail -n 1 | grep -q ": OK"

# A spec with paths relative to its own folder, from another working directory.
cat >"$work/author/specs/watering.yaml" <<'YAML'
lithe: 1
name: watering
activities:
  - {name: bddl, folders: [../activities], activity: filling_the_watering_can}
  - watering_plants
simulator: {name: symbolic, categories: ../categories.yaml}
encoder: {name: char_trigram}
learner: {name: random}
train: {episodes: 3}
YAML
(cd / && $lithe validate "$work/author/specs/watering.yaml" $plugins)
(cd / && $lithe run "$work/author/specs/watering.yaml" $plugins --out "$work/results" -q)
test -f "$work/results/runs/watering_plants/run_0/result.json"
test -f "$work/results/runs/filling_the_watering_can/run_0/result.json"

# The learner: unknown until its folder is named, and the error says how to name it.
cat >"$work/author/specs/qtable.yaml" <<'YAML'
lithe: 1
name: qtable_transfer
study: transfer
activities: [watering_plants, {name: bddl, folders: [../activities], activity: filling_the_watering_can}]
simulator: {name: symbolic, categories: ../categories.yaml}
encoder: {name: char_trigram}
learner: {name: qtable, use_mask: true}
train: {episodes: 20}
transfer:
  sources: [watering_plants]
  episodes: 10
  windows: [10]
  seeds: 1
  variants: {whole: {}, half: {value_scale: 0.5}}
YAML
if (cd / && $lithe validate "$work/author/specs/qtable.yaml" $plugins 2>"$work/qtable.err"); then
  echo "validate found the qtable learner without its folder"; exit 1
fi
grep -q "unknown learner 'qtable'" "$work/qtable.err"
grep -q -- "--plugin-path FOLDER, plugin_path: in the spec" "$work/qtable.err"
# Named in the spec, relative to the spec's folder, it is found from any working directory.
sed -i "1a plugin_path: [../../qtable_learner, ../../char_trigram_encoder, ../../watering_plants_activity]" \
  "$work/author/specs/qtable.yaml"
(cd / && $lithe validate "$work/author/specs/qtable.yaml")
# An init_from option qtable does not declare is refused (by name) before anything runs.
if (cd / && $lithe run "$work/author/specs/qtable.yaml" --set transfer.variants.half.value_scal=0.5 \
      --out "$work/qtable_bad" -q 2>"$work/variant.err"); then
  echo "a misspelled init_from option ran"; exit 1
fi
grep -q "value_scal" "$work/variant.err"
(cd / && $lithe run "$work/author/specs/qtable.yaml" --out "$work/qtable_results" -q)
test -f "$work/qtable_results/runs/watering_plants/run_0/result.json"
test -f "$work/qtable_results/transfer/half/watering_plants/filling_the_watering_can/seed_0/result.json"
grep -q 'qtable' "$work/qtable_results/results.json"
# Provenance names the files the path parameters gave, with their checksums.
grep -q '"param": *"categories"' "$work/qtable_results/results.json"
grep -q '"param": *"folders\[0\]"' "$work/qtable_results/results.json"
echo "third-party activity, encoder and learner built, checked and run from the installed lithe"
