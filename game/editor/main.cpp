// dbugsim-editor: the interactive workbench (`dbugsim edit` runs it). With --script it plays
// a scripted session and can write what the window shows to a PNG, with no display needed.
#include <CLI/CLI.hpp>
#include <cstdlib>
#include <iostream>
#include <optional>
#include <string>

#include "editor.h"
#include "engine/canvas.h"
#include "engine/file_output.h"
#include "engine/input_error.h"
#include "script.h"

int main(int argc, char** argv) {
  CLI::App app{"dbugsim edit: build a scenario, run it live, see what the planner is thinking."};
  app.name("dbugsim edit");
  std::optional<std::string> scenario;
  std::optional<std::string> script;
  std::optional<std::string> screenshot;
  int width = 1280;
  int height = 800;
  app.add_option("SCENARIO", scenario, "Scenario file to open (a new one if omitted)");
  app.add_option("--script", script, "Play a script of user input (see game/editor/script.h)");
  app.add_option("--screenshot", screenshot, "After the script, write what the window shows (PNG)")
      ->needs("--script");
  app.add_option("--width", width, "Window width in pixels")
      ->capture_default_str()
      ->check(CLI::Range(320, 8192));
  app.add_option("--height", height, "Window height in pixels")
      ->capture_default_str()
      ->check(CLI::Range(240, 8192));
  app.footer(
      "Controls: left-drag an obstacle, the start or the goal to move it; right or middle drag "
      "pans; the wheel zooms around the cursor; Space plays and pauses; Delete removes the "
      "selected obstacle; Ctrl+Z / Ctrl+Y undo and redo.\nExit status: 0 on success, 2 for bad "
      "input.\n");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    return app.exit(error) == 0 ? 0 : 2;
  }

  try {
    editor::EditorOptions options;
    options.scenarioPath = scenario;
    options.width = width;
    options.height = height;
    if (script) {
      const auto commands = editor::LoadScript(*script);
      options.frameSeconds = 1.0 / 60.0;  // scripted sessions run the same on every machine
      editor::Editor editor(options);
      editor.Frame();  // lay the panels out once so widgets have places
      editor::PlayScript(editor, commands);
      editor.Frame();
      if (screenshot) engine::WritePng(*screenshot, editor.Window().Screenshot());
      return 0;
    }
    editor::Editor editor(options);
    while (!editor.Closed()) editor.Frame();
    return 0;
  } catch (const engine::InputError& error) {
    std::cerr << error.what() << "\n";
  } catch (const engine::OutputError& error) {
    std::cerr << error.what() << "\n";
  } catch (const std::runtime_error& error) {
    std::cerr << "dbugsim edit: " << error.what() << "\n";
  }
  return 2;
}
