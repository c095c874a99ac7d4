#!/usr/bin/env bash
# What a third-party author does, from an installed lithe only: install everything into a
# scratch prefix, build the out-of-tree encoder and activity examples with find_package(lithe),
# run their tests (both conformance suites in full: the activity's through the installed
# `lithe activity check`), then run the installed lithe on them: solve a C++ activity and a
# BDDL one (--bddl), activity show, and a spec validated and run from another folder.
set -euo pipefail
build=$1 source=$2 work=$3 cxx_flags=${4:-} exe_flags=${5:-} module_flags=${6:-}
rm -rf "$work"
mkdir -p "$work"
cmake --install "$build" --prefix "$work/prefix" >/dev/null
lithe="$work/prefix/bin/lithe"
for example in char_trigram_encoder watering_plants_activity; do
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
echo "third-party activity and encoder built, checked and run from the installed lithe"
