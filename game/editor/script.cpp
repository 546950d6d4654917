// Scripted sessions.
#include "script.h"

#include <charconv>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "engine/input_error.h"

namespace editor {

namespace {

using Kind = engine::InputEvent::Kind;

struct Verb {
  std::size_t minWords;
  std::size_t maxWords;
};

const std::map<std::string, Verb>& Verbs() {
  static const std::map<std::string, Verb> verbs = {
      {"move", {2, 2}},   {"down", {2, 3}},
      {"up", {2, 3}},     {"click", {2, 3}},
      {"drag", {4, 6}},   {"wheel", {3, 3}},
      {"key", {1, 1}},    {"keydown", {1, 2}},
      {"keyup", {1, 2}},  {"type", {1, 1000}},
      {"frames", {1, 1}}, {"save_as", {1, 1000}},
      {"quit", {0, 0}},   {"click_widget", {1, 1000}},
  };
  return verbs;
}

int Button(const std::string& name) { return name == "middle" ? 2 : name == "right" ? 3 : 1; }
bool IsButton(const std::string& word) {
  return word == "left" || word == "middle" || word == "right";
}

double Number(const ScriptCommand& command, const std::string& word, const std::string& file) {
  double value;
  const auto [end, error] = std::from_chars(word.data(), word.data() + word.size(), value);
  if (error != std::errc() || end != word.data() + word.size()) {
    throw engine::InputError(file, command.line, 1,
                             "'" + word + "' is not a number in '" + command.verb + "'");
  }
  return value;
}

}  // namespace

std::vector<ScriptCommand> LoadScript(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw engine::InputError(path, 0, 0, "cannot open script");
  std::ostringstream text;
  text << in.rdbuf();
  return ParseScript(text.str(), path);
}

std::vector<ScriptCommand> ParseScript(const std::string& text, const std::string& file) {
  std::vector<ScriptCommand> commands;
  std::istringstream lines(text);
  std::string line;
  for (int number = 1; std::getline(lines, line); ++number) {
    const std::size_t first = line.find_first_not_of(" \t");
    if (first == std::string::npos || line[first] == '#') continue;
    ScriptCommand command;
    command.file = file;
    command.line = number;
    std::istringstream words(line.substr(first));
    words >> command.verb;
    const std::size_t restAt = line.find_first_not_of(" \t", first + command.verb.size());
    command.rest = restAt == std::string::npos ? "" : line.substr(restAt);
    for (std::string word; words >> word;) command.words.push_back(word);
    const auto verb = Verbs().find(command.verb);
    if (verb == Verbs().end()) {
      throw engine::InputError(file, number, static_cast<int>(first) + 1,
                               "unknown command '" + command.verb + "'");
    }
    if (command.words.size() < verb->second.minWords ||
        command.words.size() > verb->second.maxWords) {
      throw engine::InputError(file, number, static_cast<int>(first) + 1,
                               "wrong number of arguments for '" + command.verb + "'");
    }
    // Check numbers now so a bad script fails before it starts.
    for (const std::string& word : command.words) {
      if (command.verb.rfind("key", 0) == 0 || command.verb == "type" ||
          command.verb == "save_as" || command.verb == "click_widget" || IsButton(word)) {
        continue;
      }
      Number(command, word, file);
    }
    commands.push_back(std::move(command));
  }
  return commands;
}

void PlayScript(Editor& editor, const std::vector<ScriptCommand>& commands) {
  engine::Window& window = editor.Window();
  auto frame = [&] { editor.Frame(); };
  auto mouse = [&](Kind kind, double x, double y, int button = 1) {
    engine::InputEvent event;
    event.kind = kind;
    event.position = {x, y};
    event.button = button;
    window.Push(event);
  };
  for (const ScriptCommand& c : commands) {
    const auto& w = c.words;
    auto number = [&](std::size_t i) { return Number(c, w[i], c.file); };
    if (c.verb == "move") {
      mouse(Kind::MouseMove, number(0), number(1));
      frame();
    } else if (c.verb == "down" || c.verb == "up") {
      const bool named = IsButton(w[0]);
      const std::size_t at = named ? 1 : 0;
      mouse(c.verb == "down" ? Kind::MouseDown : Kind::MouseUp, number(at), number(at + 1),
            named ? Button(w[0]) : 1);
      frame();
    } else if (c.verb == "click" || c.verb == "click_widget") {
      double x, y;
      int button = 1;
      if (c.verb == "click_widget") {
        const auto rect = editor.WidgetRect(c.rest);
        if (!rect)
          throw engine::InputError("script", c.line, 1,
                                   "no widget named '" + c.rest + "' on screen");
        x = rect->Centre().x;
        y = rect->Centre().y;
      } else {
        x = number(0);
        y = number(1);
        if (w.size() == 3) button = Button(w[2]);
      }
      mouse(Kind::MouseMove, x, y);
      frame();
      mouse(Kind::MouseDown, x, y, button);
      frame();
      mouse(Kind::MouseUp, x, y, button);
      frame();
    } else if (c.verb == "drag") {
      const bool named = IsButton(w[0]);
      const std::size_t at = named ? 1 : 0;
      const int button = named ? Button(w[0]) : 1;
      const double x1 = number(at), y1 = number(at + 1), x2 = number(at + 2), y2 = number(at + 3);
      const int steps = w.size() > at + 4 ? static_cast<int>(number(at + 4)) : 10;
      mouse(Kind::MouseMove, x1, y1);
      frame();
      mouse(Kind::MouseDown, x1, y1, button);
      frame();
      for (int i = 1; i <= std::max(1, steps); ++i) {
        const double f = static_cast<double>(i) / std::max(1, steps);
        mouse(Kind::MouseMove, x1 + f * (x2 - x1), y1 + f * (y2 - y1));
        frame();
      }
      mouse(Kind::MouseUp, x2, y2, button);
      frame();
    } else if (c.verb == "wheel") {
      mouse(Kind::MouseMove, number(1), number(2));
      // A wheel sends one event per notch.
      const double notches = number(0);
      engine::InputEvent event;
      event.kind = Kind::Wheel;
      event.wheel = notches > 0 ? 1.0 : -1.0;
      for (int i = 0; i < static_cast<int>(std::abs(notches)); ++i) {
        window.Push(event);
        frame();
      }
    } else if (c.verb == "key") {
      std::string name = w[0];
      engine::InputEvent event;
      for (const auto& [prefix, flag] :
           {std::pair{"ctrl+", &event.ctrl}, {"shift+", &event.shift}}) {
        if (name.rfind(prefix, 0) == 0) {
          *flag = true;
          name = name.substr(std::string(prefix).size());
        }
      }
      // As a keyboard sends it: modifiers down, the key down and up, modifiers up.
      auto modifier = [&](const char* key, bool down) {
        engine::InputEvent press = event;
        press.kind = down ? Kind::KeyDown : Kind::KeyUp;
        press.key = key;
        if (!down) press.ctrl = press.shift = false;
        window.Push(press);
      };
      if (event.ctrl) modifier("Left Ctrl", true);
      if (event.shift) modifier("Left Shift", true);
      event.key = name;
      event.kind = Kind::KeyDown;
      window.Push(event);
      frame();
      event.kind = Kind::KeyUp;
      window.Push(event);
      if (event.shift) modifier("Left Shift", false);
      if (event.ctrl) modifier("Left Ctrl", false);
      frame();
    } else if (c.verb == "keydown" || c.verb == "keyup") {
      engine::InputEvent event;
      event.kind = c.verb == "keydown" ? Kind::KeyDown : Kind::KeyUp;
      event.key = c.rest;
      // Holding Ctrl or Shift is what makes the next clicks Ctrl+ or Shift+clicks.
      const bool held = c.verb == "keydown";
      event.ctrl = held && c.rest.find("Ctrl") != std::string::npos;
      event.shift = held && c.rest.find("Shift") != std::string::npos;
      window.Push(event);
      frame();
    } else if (c.verb == "type") {
      engine::InputEvent event;
      event.kind = Kind::Text;
      event.text = c.rest;
      window.Push(event);
      frame();
    } else if (c.verb == "frames") {
      for (int i = 0; i < static_cast<int>(number(0)); ++i) frame();
    } else if (c.verb == "save_as") {
      editor.SaveAs(c.rest);
      frame();
    } else if (c.verb == "quit") {
      window.Push(engine::InputEvent::Of(Kind::Quit));
      frame();
    }
  }
}

}  // namespace editor
