#pragma once
// What the Khronos validation layer said: its debug messenger records every warning and error
// here, so that a test can fail on any message and a user can see them all.
#include <mutex>
#include <string>
#include <vector>

namespace sdm::engine {

class ValidationMessages {
 public:
  void add(std::string message);
  std::size_t count() const;
  std::vector<std::string> all() const;
  /// Every message on its own line, or "" when there are none.
  std::string joined() const;
  void clear();

 private:
  mutable std::mutex mutex_;  // the layer may call back from any thread
  std::vector<std::string> messages_;
};

}  // namespace sdm::engine
