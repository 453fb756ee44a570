#include "EventScript.h"

#include <algorithm>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>

#include "camctl/Error.h"
#include "common/ValueParsers.h"

namespace camctl::viewer {

namespace {

using Adapter = osgGA::GUIEventAdapter;
using Kind = EventScript::Kind;

const std::map<std::string_view, int>& keyNames() {
  static const std::map<std::string_view, int> names{{"Escape", Adapter::KEY_Escape},
                                                     {"Tab", Adapter::KEY_Tab},
                                                     {"Space", Adapter::KEY_Space},
                                                     {"Return", Adapter::KEY_Return},
                                                     {"BackSpace", Adapter::KEY_BackSpace},
                                                     {"Delete", Adapter::KEY_Delete},
                                                     {"Home", Adapter::KEY_Home},
                                                     {"End", Adapter::KEY_End},
                                                     {"Left", Adapter::KEY_Left},
                                                     {"Right", Adapter::KEY_Right},
                                                     {"Up", Adapter::KEY_Up},
                                                     {"Down", Adapter::KEY_Down},
                                                     {"PageUp", Adapter::KEY_Page_Up},
                                                     {"PageDown", Adapter::KEY_Page_Down},
                                                     {"F1", Adapter::KEY_F1},
                                                     {"F2", Adapter::KEY_F2},
                                                     {"F3", Adapter::KEY_F3},
                                                     {"F4", Adapter::KEY_F4},
                                                     {"F5", Adapter::KEY_F5},
                                                     {"F6", Adapter::KEY_F6},
                                                     {"F7", Adapter::KEY_F7},
                                                     {"F8", Adapter::KEY_F8},
                                                     {"F9", Adapter::KEY_F9},
                                                     {"F10", Adapter::KEY_F10},
                                                     {"F11", Adapter::KEY_F11},
                                                     {"F12", Adapter::KEY_F12}};
  return names;
}

// The words of one line and where they came from, for "NAME:LINE: ..." messages.
class Line {
 public:
  Line(std::string_view name, int number, const std::string& text) : _where(name) {
    _where.append(":").append(std::to_string(number)).append(": ");
    std::istringstream words(text.substr(0, text.find('#')));
    for (std::string word; words >> word;) _words.push_back(word);
  }
  bool empty() const { return _words.empty(); }
  std::size_t size() const { return _words.size(); }
  const std::string& operator[](std::size_t i) const { return _words[i]; }
  [[noreturn]] void fail(const std::string& why) const { throw camctl::Error(_where + why); }

  // A number through the strict parser, reworded as "bad WHAT 'TEXT' (RULE)".
  double number(std::size_t i, const char* what, double min, double max, const char* rule) const {
    if (i >= size()) fail(std::string("missing ") + what);
    try {
      return camctl::cli::parseNumber(what, _words[i], min, max);
    } catch (const camctl::Error&) {
      fail(std::string("bad ") + what + " '" + _words[i] + "' (" + rule + ")");
    }
  }

 private:
  std::string _where;
  std::vector<std::string> _words;
};

int parseKey(const Line& line, std::size_t i) {
  if (i >= line.size()) line.fail("missing key");
  const std::string& word = line[i];
  if (word.size() == 1) return static_cast<unsigned char>(word[0]);
  const auto found = keyNames().find(word);
  if (found == keyNames().end())
    line.fail("unknown key '" + word + "' (a character, or a name such as Escape, Tab, F2)");
  return found->second;
}

int parseButton(const Line& line, std::size_t i) {
  if (i >= line.size()) line.fail("missing mouse button");
  static const std::map<std::string_view, int> buttons{{"left", 1}, {"middle", 2}, {"right", 3}};
  const auto found = buttons.find(line[i]);
  if (found == buttons.end())
    line.fail("unknown mouse button '" + line[i] + "' (left, middle or right)");
  return found->second;
}

Adapter::ScrollingMotion parseScroll(const Line& line, std::size_t i) {
  if (i >= line.size()) line.fail("missing scroll direction");
  static const std::map<std::string_view, Adapter::ScrollingMotion> directions{
      {"up", Adapter::SCROLL_UP},
      {"down", Adapter::SCROLL_DOWN},
      {"left", Adapter::SCROLL_LEFT},
      {"right", Adapter::SCROLL_RIGHT}};
  const auto found = directions.find(line[i]);
  if (found == directions.end())
    line.fail("unknown scroll direction '" + line[i] + "' (up, down, left or right)");
  return found->second;
}

// The modifier words from `i` on; anything else there is an error.
unsigned int parseModifiers(const Line& line, std::size_t i) {
  static const std::map<std::string_view, unsigned int> modifiers{{"shift", Adapter::MODKEY_SHIFT},
                                                                  {"ctrl", Adapter::MODKEY_CTRL},
                                                                  {"alt", Adapter::MODKEY_ALT}};
  unsigned int mask = 0;
  for (; i < line.size(); ++i) {
    const auto found = modifiers.find(line[i]);
    if (found == modifiers.end())
      line.fail("unexpected '" + line[i] + "' (only shift, ctrl or alt may follow)");
    mask |= found->second;
  }
  return mask;
}

void readPosition(const Line& line, std::size_t i, EventScript::Event& event) {
  constexpr double kLimit = 1e6;
  event.x = static_cast<float>(line.number(i, "x", -kLimit, kLimit, "window pixels"));
  event.y = static_cast<float>(line.number(i + 1, "y", -kLimit, kLimit, "window pixels"));
}

// The events of one non-empty line (two for "key" and "click").
std::vector<EventScript::Event> parseLine(const Line& line) {
  EventScript::Event event;
  event.time = line.number(0, "time", 0.0, 1e9, "seconds >= 0");
  if (line.size() < 2) line.fail("missing event after the time");
  const std::string& what = line[1];
  std::size_t rest = 2;
  if (what == "key" || what == "keydown" || what == "keyup") {
    event.key = parseKey(line, 2);
    event.kind = what == "keyup" ? Kind::KeyUp : Kind::KeyDown;
    rest = 3;
  } else if (what == "push" || what == "release" || what == "click") {
    event.button = parseButton(line, 2);
    readPosition(line, 3, event);
    event.kind = what == "release" ? Kind::Release : Kind::Push;
    rest = 5;
  } else if (what == "move" || what == "drag") {
    readPosition(line, 2, event);
    rest = 4;
  } else if (what == "scroll") {
    event.scroll = parseScroll(line, 2);
    readPosition(line, 3, event);
    event.kind = Kind::Scroll;
    rest = 5;
  } else {
    line.fail("unknown event '" + what +
              "' (key, keydown, keyup, push, release, click, move, drag or scroll)");
  }
  event.modifiers = parseModifiers(line, rest);
  if (what != "key" && what != "click") return {event};
  EventScript::Event second = event;
  second.kind = what == "key" ? Kind::KeyUp : Kind::Release;
  return {event, second};
}

}  // namespace

EventScript EventScript::parse(std::string_view text, std::string_view name) {
  EventScript script;
  std::istringstream in{std::string(text)};
  int number = 0;
  for (std::string text; std::getline(in, text);) {
    const Line line(name, ++number, text);
    if (line.empty()) continue;
    for (const Event& event : parseLine(line)) script._events.push_back(event);
  }
  std::stable_sort(script._events.begin(), script._events.end(),
                   [](const Event& a, const Event& b) { return a.time < b.time; });
  return script;
}

EventScript EventScript::read(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw camctl::Error("cannot read events file '" + file.string() + "'");
  std::stringstream text;
  text << in.rdbuf();
  return parse(text.str(), file.string());
}

void EventScript::dispatchUntil(double time, osgGA::EventQueue& queue) {
  for (; _next < _events.size() && _events[_next].time <= time; ++_next)
    send(_events[_next], queue);
}

void EventScript::send(const Event& event, osgGA::EventQueue& queue) {
  // The modifiers of this event only; what the keyboard holds is restored after it.
  Adapter& state = *queue.getCurrentEventState();
  const int held = state.getModKeyMask();
  state.setModKeyMask(held | static_cast<int>(event.modifiers));
  switch (event.kind) {
    case Kind::KeyDown:
      queue.keyPress(event.key);
      break;
    case Kind::KeyUp:
      queue.keyRelease(event.key);
      break;
    case Kind::Push:
      queue.mouseButtonPress(event.x, event.y, event.button);
      break;
    case Kind::Release:
      queue.mouseButtonRelease(event.x, event.y, event.button);
      break;
    case Kind::Move:
      queue.mouseMotion(event.x, event.y);
      break;
    case Kind::Scroll:
      queue.mouseMotion(event.x, event.y);
      queue.mouseScroll(event.scroll);
      break;
  }
  state.setModKeyMask(held);
}

}  // namespace camctl::viewer
