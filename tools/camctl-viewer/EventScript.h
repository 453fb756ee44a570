#pragma once
// A timed list of key and mouse events for reproducible camctl-viewer runs (--events FILE),
// injected into the viewer window's osgGA::EventQueue as the window system's own events
// would be. One event a line, words separated by blanks, '#' starts a comment:
//
//   TIME key K [MODS]             press and release K
//   TIME keydown K | keyup K      K: a character ('h', '1', 'S') or a name (Escape, Tab,
//                                 Space, Return, BackSpace, Delete, Home, End, Left, Right,
//                                 Up, Down, PageUp, PageDown, F1..F12)
//   TIME push B X Y [MODS]        B: left, middle or right
//   TIME release B X Y [MODS]
//   TIME click B X Y [MODS]       push and release
//   TIME move X Y | drag X Y      pointer motion (drag: with a button held)
//   TIME scroll D X Y [MODS]      D: up, down, left or right
//
// TIME: seconds since the first frame (the windowed viewer's reference time; headless
// frames are ViewerOptions::kHeadlessFps apart); events are sent before the first frame at
// or after their time, lines with equal times in file order. X Y: window pixels, origin at
// the top-left corner, as a user sees them. MODS: shift, ctrl, alt, held for that event.
#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include <osgGA/EventQueue>

namespace camctl::viewer {

class EventScript {
 public:
  enum class Kind { KeyDown, KeyUp, Push, Release, Move, Scroll };
  struct Event {
    double time = 0.0;
    Kind kind = Kind::Move;
    int key = 0;     // osgGA::GUIEventAdapter::KeySymbol or character
    int button = 0;  // 1 left, 2 middle, 3 right (osgGA's numbering)
    float x = 0.0f, y = 0.0f;
    osgGA::GUIEventAdapter::ScrollingMotion scroll = osgGA::GUIEventAdapter::SCROLL_NONE;
    unsigned int modifiers = 0;  // osgGA::GUIEventAdapter::ModKeyMask
  };

  EventScript() = default;
  // Throws camctl::Error("NAME:LINE: what is wrong") for a bad line, or naming the file
  // when it cannot be read.
  static EventScript read(const std::filesystem::path& file);
  static EventScript parse(std::string_view text, std::string_view name);

  const std::vector<Event>& events() const { return _events; }
  // Sends every event not sent yet whose time is <= `time`.
  void dispatchUntil(double time, osgGA::EventQueue& queue);
  bool finished() const { return _next >= _events.size(); }

 private:
  static void send(const Event& event, osgGA::EventQueue& queue);

  std::vector<Event> _events;  // sorted by time, stable
  std::size_t _next = 0;
};

}  // namespace camctl::viewer
