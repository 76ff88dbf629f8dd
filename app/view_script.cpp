// Parsing and checking viewer scripts (see view_script.h).
#include "app/view_script.h"

#include <cmath>
#include <cstdint>
#include <optional>
#include <sstream>

#include "app/window.h"
#include "core/base/limits.h"
#include "core/base/message_text.h"
#include "core/base/text_file.h"
#include "core/render/frame/settings_io.h"

namespace specula::app {
namespace {

// Window positions and drags: far beyond any window, still exact as floats.
constexpr double kMaxPixels = 1e6;

struct ViewerSetting {
  const char* name;
  std::vector<const char*> values;  // empty: a number within `range`
  ValueRange range = {};
};

const std::vector<ViewerSetting>& viewerSettings() {
  static const std::vector<ViewerSetting> kSettings = {
      {"exr", {"on", "off"}},
      {"camera-mode", {"orbit", "fly"}},
      {"time", {}, kTimeRange},  // --time's and the settings files' range
      {"play", {"on", "off"}},
      {"panels", {"on", "off"}},
      {"help", {"on", "off"}},
      {"reference-view", {"render", "side-by-side", "difference"}},
  };
  return kSettings;
}

bool isNumber(const std::string& text, bool integer) {
  if (text.empty()) return false;
  std::size_t used = 0;
  try {
    if (integer) {
      (void)std::stoll(text, &used);
    } else {
      const double v = std::stod(text, &used);
      if (!std::isfinite(v)) return false;
    }
  } catch (const std::exception&) {
    return false;
  }
  return used == text.size();
}

// A number within [lo, hi] (window positions and drags: std::stof must hold it).
bool isNumberIn(const std::string& text, double lo, double hi) {
  if (!isNumber(text, false)) return false;
  const double v = std::stod(text);
  return v >= lo && v <= hi;
}

std::string verbList() {
  return "set, wait, wait-reference, camera, orbit, pan, key, hold, mouse, click, wheel, "
         "resize, select-node, open, reference, bench, wait-bench, screenshot, screenshot-window, quit";
}

std::string unknownKey(const std::string& name) {
  return "unknown key '" + printableForMessage(name) +
         "' (letters, digits, F1-F12, Space, Escape, Tab, Enter, [, ], arrows)";
}

// Checks one command; returns "" or what is wrong.
// `set NAME VALUE`: a render setting of the table (any but the size) or one of the viewer's.
std::string checkSet(const std::string& name, const std::string& value) {
  if (const SettingField* field = findSettingField(name)) {
    if (isSizeField(*field))
      return name + ": the viewer renders at its window's size; use --size WxH";
    RenderSettings scratch;
    Status status = setSettingFromText(*field, scratch, value);
    return status ? "" : status.error().message;
  }
  for (const ViewerSetting& s : viewerSettings()) {
    if (name != s.name) continue;
    if (s.values.empty()) {
      if (!isNumber(value, false))
        return name + ": expected a number, got '" + printableForMessage(value) + "'";
      const Status in = checkRange(s.range, std::stod(value), name);
      return in ? "" : in.error().message;
    }
    std::string allowed;
    for (const char* v : s.values) {
      if (value == v) return "";
      allowed += allowed.empty() ? v : std::string(" or ") + v;
    }
    return name + ": expected " + allowed + ", got '" + printableForMessage(value) + "'";
  }
  std::string names;
  for (const SettingField& f : settingFields()) names += std::string(names.empty() ? "" : ", ") + f.name;
  for (const ViewerSetting& s : viewerSettings()) names += std::string(", ") + s.name;
  return "unknown setting '" + name + "' (known: " + names + ")";
}

// The mouse, key and window verbs: "" when fine, what is wrong, or nullopt for another verb.
std::optional<std::string> checkInput(const ScriptCommand& c) {
  const std::size_t n = c.args.size();
  if (c.verb == "orbit" || c.verb == "pan" || c.verb == "mouse" || c.verb == "click") {
    const bool drag = c.verb == "orbit" || c.verb == "pan";
    if (n != 2 || !isNumberIn(c.args[0], -kMaxPixels, kMaxPixels) ||
        !isNumberIn(c.args[1], -kMaxPixels, kMaxPixels))
      return "usage: " + c.verb + (drag ? " DX DY" : " X Y") + " (logical pixels, -1e6 to 1e6)";
    return "";
  }
  if (c.verb == "select-node") {
    if (n != 1 || !isNumber(c.args[0], true) || std::stoll(c.args[0]) < 0 ||
        std::stoll(c.args[0]) > 1000000)
      return "usage: select-node N (a reflection tree node, 1 or more; 0 deselects)";
    return "";
  }
  if (c.verb == "wheel") {
    if (n != 1 || !isNumberIn(c.args[0], -1000.0, 1000.0))
      return "usage: wheel NOTCHES (-1000 to 1000, positive away from the user)";
    return "";
  }
  if (c.verb == "key") {
    if (n != 1) return "usage: key NAME";
    return keyFromName(c.args[0]) < 0 ? unknownKey(c.args[0]) : "";
  }
  if (c.verb == "hold") {
    if (n != 2 || !isNumber(c.args[1], true) || std::stoll(c.args[1]) < 1 ||
        std::stoll(c.args[1]) > 1000000)
      return "usage: hold KEY FRAMES (1 to 1000000)";
    return keyFromName(c.args[0]) < 0 ? unknownKey(c.args[0]) : "";
  }
  if (c.verb == "resize") {
    const std::string usage =
        "usage: resize WIDTH HEIGHT (logical pixels, 1 to " + std::to_string(kMaxImageSize) + ")";
    if (n != 2) return usage;
    for (const std::string& a : c.args) {
      if (!isNumber(a, true) || std::stoll(a) < 1 || std::stoll(a) > kMaxImageSize) return usage;
    }
    return "";
  }
  return std::nullopt;
}

std::string check(const ScriptCommand& c) {
  const std::size_t n = c.args.size();
  auto count = [&](std::size_t lo, std::size_t hi, const char* usage) -> std::string {
    if (n < lo || n > hi) return std::string("usage: ") + usage;
    return "";
  };
  if (c.verb == "set") return n == 2 ? checkSet(c.args[0], c.args[1]) : "usage: set NAME VALUE";
  if (c.verb == "wait") {
    if (n != 1 || !isNumber(c.args[0], true) || std::stoll(c.args[0]) < 0 || std::stoll(c.args[0]) > 1000000)
      return "usage: wait FRAMES (0 to 1000000)";
    return "";
  }
  if (c.verb == "camera") {
    if (n != 1 || !isNumber(c.args[0], true) || std::stoll(c.args[0]) < 0) return "usage: camera N (0-based)";
    return "";
  }
  if (auto input = checkInput(c)) return *input;
  if (c.verb == "open") return count(1, 1, "open FILE");
  if (c.verb == "screenshot") return count(0, 1, "screenshot [FILE]");
  if (c.verb == "screenshot-window") return count(1, 1, "screenshot-window FILE");
  if (c.verb == "bench") return count(0, 1, "bench [FILE.csv]");
  if (c.verb == "reference" || c.verb == "wait-reference" || c.verb == "wait-bench" || c.verb == "quit")
    return count(0, 0, c.verb.c_str());
  return "unknown command '" + c.verb + "' (known: " + verbList() + ")";
}

}  // namespace

Result<Script> parseScript(const std::string& text, const std::string& path) {
  Script script;
  script.path = path;
  std::istringstream lines(text);
  std::string line;
  for (int number = 1; std::getline(lines, line); ++number) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const auto first = line.find_first_not_of(" \t");
    if (first == std::string::npos || line[first] == '#') continue;
    ScriptCommand command;
    command.line = number;
    std::istringstream words(line.substr(first));
    words >> command.verb;
    // File arguments keep their spaces: the rest of the line, trimmed.
    if (command.verb == "open" || command.verb == "screenshot" || command.verb == "screenshot-window" ||
        command.verb == "bench") {
      std::string rest;
      std::getline(words, rest);
      const auto b = rest.find_first_not_of(" \t");
      const auto e = rest.find_last_not_of(" \t");
      if (b != std::string::npos) command.args.push_back(rest.substr(b, e - b + 1));
    } else {
      for (std::string word; words >> word;) command.args.push_back(word);
    }
    const std::string problem = check(command);
    if (!problem.empty()) return makeError(path + ":" + std::to_string(number) + ": " + problem);
    script.commands.push_back(std::move(command));
  }
  return script;
}

Result<Script> readScript(const std::string& path) {
  // Regular files only, capped: a FIFO or /dev/urandom is refused, not read for ever.
  constexpr std::uint64_t kMaxScriptBytes = 1u << 20;
  auto text = readTextFile(path, kMaxScriptBytes);
  if (!text) return text.error();
  return parseScript(*text, path);
}

}  // namespace specula::app
