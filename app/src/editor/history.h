// texstitch editor: undo and redo. The stack of stitches is non-destructive (a project is a small
// struct of boxes and options; the textures are recomputed from it), so each step stores a copy of
// the project, a few hundred bytes a stitch, and never a texture.
#pragma once

#include <cstddef>
#include <deque>
#include <utility>

namespace texstitch::editor {

template <class State>
class History {
  public:
    explicit History(State initial, std::size_t limit = 1000)
        : current_(std::move(initial)), limit_(limit) {}

    const State& current() const { return current_; }

    // Records `next` as a new step after the current one; the redo branch is dropped.
    void push(State next) {
        undo_.push_back(std::move(current_));
        if (undo_.size() > limit_) undo_.pop_front();
        current_ = std::move(next);
        redo_.clear();
    }
    // Replaces the current state without a new step (e.g. the many updates of one drag, after
    // the drag's first push).
    void amend(State next) { current_ = std::move(next); }

    bool can_undo() const { return !undo_.empty(); }
    bool can_redo() const { return !redo_.empty(); }
    bool undo() {
        if (undo_.empty()) return false;
        redo_.push_back(std::move(current_));
        current_ = std::move(undo_.back());
        undo_.pop_back();
        return true;
    }
    bool redo() {
        if (redo_.empty()) return false;
        undo_.push_back(std::move(current_));
        current_ = std::move(redo_.back());
        redo_.pop_back();
        return true;
    }
    std::size_t undo_steps() const { return undo_.size(); }

  private:
    State current_;
    std::deque<State> undo_, redo_;
    std::size_t limit_;
};

}  // namespace texstitch::editor
