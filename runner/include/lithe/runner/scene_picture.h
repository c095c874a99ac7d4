// A labelled picture of a simulator's scene, so that a user can see what the state text
// describes (`lithe scene render`, the Python package's Env.render).
#ifndef LITHE_RUNNER_SCENE_PICTURE_H_
#define LITHE_RUNNER_SCENE_PICTURE_H_

#include <filesystem>
#include <string>

#include "lithe/sdk/types.h"

namespace lithe::runner {

// The SVG document of the scene `r` is in, drawn from its geometry metrics (reset option
// `geometry`; simbody reports them); "" when `r` carries none.
std::string scene_svg(const StepResult& r, const Spaces& spaces, const std::string& title);

// The PNG bytes of `svg`, by rsvg-convert (librsvg2-bin) in a private temporary folder; `out`
// names the file meant in error messages.
std::string svg_to_png(const std::string& svg, const std::filesystem::path& out);

}  // namespace lithe::runner

#endif  // LITHE_RUNNER_SCENE_PICTURE_H_
