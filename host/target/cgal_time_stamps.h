#pragma once
// Vertex and cell bases that carry CGAL's time stamps (included by .cpp files that build CGAL
// triangulations).
//
// CGAL orders handles by address unless their type has a time stamp, and CGAL's surface mesher
// keeps its bad vertices and edges in sets of handles: the same input then meshes differently
// when the heap is laid out differently (another backend, another run). With time stamps the
// handles compare in creation order, and the mesh depends on the input alone.
#include <CGAL/tags.h>

#include <cstddef>
#include <unordered_map>

namespace sdm::cgal {

template <class Base>
class WithTimeStamp : public Base {
 public:
  using Base::Base;
  using Has_timestamp = CGAL::Tag_true;

  template <class Tds>
  struct Rebind_TDS {
    using Other = WithTimeStamp<typename Base::template Rebind_TDS<Tds>::Other>;
  };

  std::size_t time_stamp() const { return stamp_; }
  void set_time_stamp(std::size_t stamp) { stamp_ = stamp; }

 private:
  std::size_t stamp_ = std::size_t(-1);
};

}  // namespace sdm::cgal

namespace sdm::cgal {

/// A time stamper for element types that cannot carry a stamp (CGAL's fixed triangulation inside
/// Poisson_reconstruction_function): the stamps live in a table by address, one per thread,
/// written each time the container hands out a slot. Specialize CGAL::Time_stamper_impl<T> as
/// this before anything instantiates the container of T.
template <class T>
struct TableTimeStamper {
  static std::unordered_map<const T*, std::size_t>& table() {
    thread_local std::unordered_map<const T*, std::size_t> stamps;
    return stamps;
  }
  /// Forgets the stamps of elements that no longer exist; call when no container of T is alive.
  static void reset() {
    table().clear();
    table().max_load_factor(0.5f);  // short probe chains: every handle comparison looks up two stamps
  }

  static void initialize_time_stamp(T*) {}
  template <class Counter>
  static void set_time_stamp(T* element, Counter& counter) {
    table()[element] = counter++;
  }
  static std::size_t time_stamp(const T* element) {
    if (element == nullptr) return std::size_t(-1);
    const auto it = table().find(element);
    return it == table().end() ? std::size_t(-1) : it->second;
  }
  static std::size_t hash_value(const T* element) { return time_stamp(element); }
  static bool less(const T* a, const T* b) {
    if (a == nullptr) return b != nullptr;
    if (b == nullptr) return false;
    return time_stamp(a) < time_stamp(b);
  }
};

}  // namespace sdm::cgal
