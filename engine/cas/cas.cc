#include "engine/cas/cas.h"

#include <cassert>
#include <cstdio>
#include <cstdlib>

#include "engine/cas/type_system.h"

namespace sherlock {

Cas::Cas(std::shared_ptr<const Frame> frame)
    : frame_(std::move(frame)),
      views_(std::make_unique<ViewSlot[]>(TypeSystem::Global().view_count())),
      view_count_(TypeSystem::Global().view_count()) {
  assert(frame_ != nullptr);
}

Cas::Cas(const Cas& other)
    : frame_(other.frame_),
      views_(std::make_unique<ViewSlot[]>(other.view_count_)),
      view_count_(other.view_count_),
      hypotheses_(other.hypotheses_),
      scene_(other.scene_) {
  for (size_t i = 0; i < view_count_; ++i) {
    std::lock_guard lock(other.views_[i].mu);
    views_[i].ptr = other.views_[i].ptr;
    views_[i].type = other.views_[i].type;
    views_[i].derived = other.views_[i].derived;
  }
}

std::pair<std::shared_ptr<const void>, std::type_index> Cas::GetView(std::string_view name) const {
  const std::optional<int> id = TypeSystem::Global().ViewId(name);
  if (!id || static_cast<size_t>(*id) >= view_count_) return {nullptr, typeid(void)};
  ViewSlot& slot = views_[*id];
  std::lock_guard lock(slot.mu);
  if (slot.ptr == nullptr && !slot.derived) {
    const ViewSpec spec = TypeSystem::Global().view(*id);
    if (spec.derive) {
      slot.derived = true;  // derive at most once, even when it yields nothing
      slot.ptr = spec.derive(*this);
      if (slot.ptr != nullptr) slot.type = spec.derive_type;
    }
  }
  return {slot.ptr, slot.type};
}

void Cas::PutView(std::string_view name, std::shared_ptr<const void> view, std::type_index type) {
  const std::optional<int> id = TypeSystem::Global().ViewId(name);
  if (!id || static_cast<size_t>(*id) >= view_count_) {
    std::fprintf(stderr, "Cas: view '%.*s' is not registered\n", static_cast<int>(name.size()),
                 name.data());
    std::abort();  // a programmer error: every annotator registers its views at start-up
  }
  ViewSlot& slot = views_[*id];
  std::lock_guard lock(slot.mu);
  slot.ptr = std::move(view);
  slot.type = type;
}

bool Cas::HasView(std::string_view name) const { return GetView(name).first != nullptr; }

Hypothesis& Cas::AddHypothesis(std::vector<int32_t> pixels) {
  const Roi roi = RoiOfPixels(pixels, frame_->intrinsics.width);
  return hypotheses_.emplace_back(static_cast<int>(hypotheses_.size()), std::move(pixels), roi);
}

}  // namespace sherlock
