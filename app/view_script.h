// The viewer's input scripts (`specula view --script FILE`): one command per line, run one per
// frame, for tests and for reproducible screenshots. Parsed and checked in full before the
// window opens, so a typo fails at once with its line number. No window system, no GL.
//
//   # comment                    blank lines and comments are skipped
//   set NAME VALUE               a render setting by key or name (set depth 2, set depth scene,
//                                set method stencil, set culling off, set map-size 256), as the
//                                settings table spells it (core/render/frame/settings_io.h), or a
//                                viewer setting: exr on|off, camera-mode orbit|fly, time
//                                SECONDS, play on|off, panels on|off, help on|off,
//                                reference-view render|side-by-side|difference
//   wait N                       N frames
//   wait-reference               until the reference started by `reference` is done
//   camera N                     glTF camera N (0-based)
//   orbit DX DY                  a drag of DX, DY logical pixels with the current camera mode
//   pan DX DY                    a right (or middle) drag of DX, DY logical pixels
//   key NAME                     a key pressed and released in one frame (P, F1, Space, [, 2,
//                                Escape); W A S D Q E move the camera one frame's step
//   hold KEY FRAMES              KEY pressed, held for FRAMES frames (the fly keys move the
//                                camera each of them), then released; the script waits
//   mouse X Y                    moves the mouse to logical pixel (X, Y) (hover a tree node)
//   click X Y                    moves the mouse to (X, Y) and clicks the left button there: a
//                                press, and the release on the next frame (a widget acts on
//                                it); the next command runs on the frame after
//   select-node N                selects node N of the last frame's reflection tree (the tree
//                                panel's numbering, 0 = none) as a click on it does: the maps
//                                panel shows the map its reflection was drawn from; fails when
//                                the last frame has no such node
//   wheel NOTCHES                the mouse wheel at the mouse (over the scene: dolly; over a
//                                panel: scroll), positive away from the user
//   resize WIDTH HEIGHT          resizes the window (logical pixels); the next command runs once
//                                the window has that size, and fails the script when the window
//                                system refuses it
//   open FILE                    opens a scene as a drop would
//   reference                    starts the ray-traced reference of the current view
//   bench [FILE.csv]             the live bench of the current view (tracing its reference
//                                first when there is none for it); FILE gets its rows as CSV
//   wait-bench                   until the bench is done
//   screenshot [FILE]            the rendered image (PNG, or EXR by extension) and FILE.json
//                                beside it; no FILE: a timestamped name
//   screenshot-window FILE       the whole window with its panels, as a PNG
//   quit                         closes the viewer (exit code 0)
//
// While a script runs the mouse is the script's (mouse, click, wheel): the real one is ignored,
// so that a run gives the same frames wherever the pointer is.
#pragma once

#include <string>
#include <vector>

#include "core/base/result.h"

namespace specula::app {

struct ScriptCommand {
  int line = 0;                   // 1-based line in the file
  std::string verb;               // "set", "wait", ...
  std::vector<std::string> args;  // whitespace-separated; a FILE argument keeps its spaces
};

struct Script {
  std::string path;
  std::vector<ScriptCommand> commands;
};

// Checks every command: known verb, argument count, numbers, setting names and values.
// Errors: "FILE:LINE: unknown command 'jump' (...)" and the like.
Result<Script> parseScript(const std::string& text, const std::string& path);
Result<Script> readScript(const std::string& path);

}  // namespace specula::app
