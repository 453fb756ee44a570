// EventScript: the line format of camctl-viewer --events and what it sends to the queue.
#include "EventScript.h"

#include <gtest/gtest.h>
#include <osgGA/EventQueue>

#include "camctl/Error.h"

namespace {

using camctl::viewer::EventScript;
using Adapter = osgGA::GUIEventAdapter;
using Kind = EventScript::Kind;

std::string errorOf(const std::string& text) {
  try {
    EventScript::parse(text, "ev.txt");
  } catch (const camctl::Error& error) {
    return error.what();
  }
  return "";
}

TEST(EventScript, KeysBecomePressAndRelease) {
  const EventScript script = EventScript::parse("0.5 key h\n1 key Escape # quit\n", "ev.txt");
  ASSERT_EQ(script.events().size(), 4u);
  EXPECT_EQ(script.events()[0].kind, Kind::KeyDown);
  EXPECT_EQ(script.events()[0].key, 'h');
  EXPECT_EQ(script.events()[1].kind, Kind::KeyUp);
  EXPECT_EQ(script.events()[3].key, Adapter::KEY_Escape);
  EXPECT_DOUBLE_EQ(script.events()[2].time, 1.0);
}

TEST(EventScript, MouseEventsWithModifiers) {
  const EventScript script = EventScript::parse(
      "1.0 push left 640 360 shift\n1.1 drag 700 360\n1.2 release right 700 361 ctrl alt\n"
      "2 scroll down 10 20\n",
      "ev.txt");
  ASSERT_EQ(script.events().size(), 4u);
  EXPECT_EQ(script.events()[0].button, 1);
  EXPECT_EQ(script.events()[0].modifiers, unsigned(Adapter::MODKEY_SHIFT));
  EXPECT_EQ(script.events()[1].kind, Kind::Move);
  EXPECT_FLOAT_EQ(script.events()[1].x, 700.0f);
  EXPECT_EQ(script.events()[2].button, 3);
  EXPECT_EQ(script.events()[2].modifiers, unsigned(Adapter::MODKEY_CTRL | Adapter::MODKEY_ALT));
  EXPECT_EQ(script.events()[3].scroll, Adapter::SCROLL_DOWN);
}

TEST(EventScript, SortedByTimeKeepingTheFileOrderOfEqualTimes) {
  const EventScript script = EventScript::parse("2 key b\n1 key a\n1 key c\n", "ev.txt");
  std::string keys;
  for (const auto& event : script.events())
    if (event.kind == Kind::KeyDown) keys += char(event.key);
  EXPECT_EQ(keys, "acb");
}

TEST(EventScript, BadLinesNameFileAndLine) {
  EXPECT_EQ(errorOf("0 key h\nsoon key h\n"), "ev.txt:2: bad time 'soon' (seconds >= 0)");
  EXPECT_EQ(errorOf("-1 key h\n"), "ev.txt:1: bad time '-1' (seconds >= 0)");
  EXPECT_EQ(errorOf("1\n"), "ev.txt:1: missing event after the time");
  EXPECT_EQ(errorOf("1 key\n"), "ev.txt:1: missing key");
  EXPECT_NE(errorOf("1 key Esc\n").find("ev.txt:1: unknown key 'Esc'"), std::string::npos);
  EXPECT_NE(errorOf("1 push up 1 2\n").find("unknown mouse button 'up'"), std::string::npos);
  EXPECT_EQ(errorOf("1 push left 1\n"), "ev.txt:1: missing y");
  EXPECT_EQ(errorOf("1 move 1 2x\n"), "ev.txt:1: bad y '2x' (window pixels)");
  EXPECT_NE(errorOf("1 move 1 2 3\n").find("unexpected '3'"), std::string::npos);
  EXPECT_NE(errorOf("1 scroll sideways 1 2\n").find("unknown scroll direction"), std::string::npos);
  EXPECT_NE(errorOf("1 jump\n").find("ev.txt:1: unknown event 'jump'"), std::string::npos);
}

TEST(EventScript, DispatchSendsWhatIsDueWithItsModifiersOnly) {
  EventScript script = EventScript::parse("0 click left 5 6 shift\n1 key a\n", "ev.txt");
  osg::ref_ptr<osgGA::EventQueue> queue = new osgGA::EventQueue;
  script.dispatchUntil(0.5, *queue);
  osgGA::EventQueue::Events events;
  queue->takeEvents(events);
  ASSERT_EQ(events.size(), 2u);
  const Adapter* push = events.front()->asGUIEventAdapter();
  EXPECT_EQ(push->getEventType(), Adapter::PUSH);
  EXPECT_EQ(push->getModKeyMask() & Adapter::MODKEY_SHIFT, Adapter::MODKEY_SHIFT);
  EXPECT_FLOAT_EQ(push->getX(), 5.0f);
  EXPECT_EQ(queue->getCurrentEventState()->getModKeyMask(), 0);
  EXPECT_FALSE(script.finished());
  script.dispatchUntil(1.0, *queue);
  EXPECT_TRUE(script.finished());
}

}  // namespace
