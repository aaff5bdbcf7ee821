#include "trainer/window/input_queue.h"

namespace volpaint {

void InputQueue::push_key(int key, bool down) {
    if (key >= 0 && key < InputState::kKeys) events_.push_back({Kind::Key, key, down, {}});
}

void InputQueue::push_button(int button, bool down) {
    if (button >= 0 && button < InputState::kButtons)
        events_.push_back({Kind::Button, button, down, {}});
}

void InputQueue::push_cursor(float x, float y) {
    events_.push_back({Kind::Cursor, 0, false, {x, y}});
}

void InputQueue::push_cursor_inside(bool inside) {
    events_.push_back({Kind::Inside, 0, inside, {}});
}

void InputQueue::push_wheel(float steps) {
    if (steps != 0) events_.push_back({Kind::Wheel, 0, false, {0, steps}});
}

namespace {
bool is_modifier(int key) {
    return key >= InputState::kFirstModifier && key <= InputState::kLastModifier;
}
}  // namespace

std::size_t InputQueue::replay_frame(InputState& state) {
    state.cursor_path.clear();
    state.wheel = 0;
    std::array<bool, InputState::kKeys> key_changed{};
    bool key_pressed = false;  // a key other than a modifier went down in this frame
    bool any_key_changed = false, wheel_turned = false;
    std::size_t applied = 0;
    while (!events_.empty()) {
        const Event& e = events_.front();
        if (e.kind == Kind::Button) {  // a button change gets a frame of its own
            if (applied > 0) break;
            state.buttons[e.code] = e.down;
            events_.pop_front();
            return 1;
        }
        if (e.kind == Kind::Key) {
            if (key_changed[e.code]) break;  // the second change of one key: next frame
            if (is_modifier(e.code) && key_pressed) break;  // the chord keeps its modifiers
            if (wheel_turned) break;  // the wheel's steps keep the keys they were made with
            key_changed[e.code] = any_key_changed = true;
            key_pressed |= e.down && !is_modifier(e.code);
            state.keys[e.code] = e.down;
        } else if (e.kind == Kind::Wheel) {
            if (any_key_changed) break;
            state.wheel += e.at.y;
            wheel_turned = true;
        } else if (e.kind == Kind::Cursor) {
            state.cursor = e.at;
            state.cursor_path.push_back(e.at);
        } else {
            state.cursor_inside = e.down;
        }
        events_.pop_front();
        ++applied;
    }
    return applied;
}

}  // namespace volpaint
