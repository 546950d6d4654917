// Scripted sessions: a small file of user input (mouse, keys, typing, frames, save) played
// into the editor through SDL's event queue, the path a person's input takes.
//
//   move X Y                  the mouse to window pixel (X, Y)
//   down|up [left|middle|right] X Y
//   click X Y [left|middle|right]
//   drag [left|middle|right] X1 Y1 X2 Y2 [STEPS]
//   wheel NOTCHES X Y
//   key [ctrl+][shift+]NAME   an SDL key name: Z, Delete, Return, Space, A, ...
//   keydown|keyup NAME        hold or release a key ("Left Ctrl" for Ctrl+click)
//   type TEXT                 the rest of the line, typed
//   click_widget NAME         click the centre of a named field (x(t), y(t), time, ...)
//   frames N                  run N frames
//   save_as PATH              File > Save as
//   quit                      close the window
// Blank lines and lines starting with # are ignored.
#pragma once

#include <string>
#include <vector>

#include "editor.h"

namespace editor {

/// One parsed line.
struct ScriptCommand {
  std::string file;  ///< the script it came from, for messages
  int line = 0;
  std::string verb;
  std::vector<std::string> words;  ///< arguments split on spaces
  std::string rest;                ///< everything after the verb, for `type` and `save_as`
};

/// Parses a script file. Throws engine::InputError naming the file and line.
std::vector<ScriptCommand> LoadScript(const std::string& path);

/// Parses script text; file names it in errors.
std::vector<ScriptCommand> ParseScript(const std::string& text, const std::string& file);

/// Plays commands into the editor, running frames as a person's input would need them.
void PlayScript(Editor& editor, const std::vector<ScriptCommand>& commands);

}  // namespace editor
