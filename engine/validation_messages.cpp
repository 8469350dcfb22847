#include "validation_messages.h"

namespace sdm::engine {

void ValidationMessages::add(std::string message) {
  const std::lock_guard lock(mutex_);
  messages_.push_back(std::move(message));
}

std::size_t ValidationMessages::count() const {
  const std::lock_guard lock(mutex_);
  return messages_.size();
}

std::vector<std::string> ValidationMessages::all() const {
  const std::lock_guard lock(mutex_);
  return messages_;
}

std::string ValidationMessages::joined() const {
  const std::lock_guard lock(mutex_);
  std::string text;
  for (const std::string& m : messages_) text += m + "\n";
  return text;
}

void ValidationMessages::clear() {
  const std::lock_guard lock(mutex_);
  messages_.clear();
}

}  // namespace sdm::engine
