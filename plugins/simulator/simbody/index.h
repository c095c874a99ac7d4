// Typed indices for the scene, in the spirit of Simbody's MobilizedBodyIndex: an activity
// object, a body of the scene and a room of the floor plan are three different numbers, and
// mixing them up is a compile error. An index converts to and from int only explicitly
// (ObjectIndex{3}, .value()), and IndexedVector takes only its own index type.
//
// The world model's Kinematics seam speaks plain ints for activity objects (Relations, the
// episode); the scene converts at its public functions.
#ifndef LITHE_PLUGINS_SIMULATOR_SIMBODY_INDEX_H_
#define LITHE_PLUGINS_SIMULATOR_SIMBODY_INDEX_H_

#include <cstddef>
#include <utility>
#include <vector>

namespace lithe::simbody {

template <class Tag>
class Index {
 public:
  constexpr Index() = default;  // invalid
  constexpr explicit Index(int value) : value_(value) {}
  // For a loop over a container's size_t positions.
  static constexpr Index at(size_t position) { return Index(static_cast<int>(position)); }

  constexpr int value() const { return value_; }
  constexpr bool valid() const { return value_ >= 0; }
  constexpr size_t position() const { return static_cast<size_t>(value_); }

  friend constexpr bool operator==(Index a, Index b) { return a.value_ == b.value_; }
  friend constexpr bool operator!=(Index a, Index b) { return a.value_ != b.value_; }
  friend constexpr bool operator<(Index a, Index b) { return a.value_ < b.value_; }

 private:
  int value_ = -1;
};

using ObjectIndex = Index<struct ObjectIndexTag>;  // an activity object (ActivityData::objects)
using BodyIndex = Index<struct BodyIndexTag>;      // a body of the scene (floors, furniture, ...)
using RoomIndex = Index<struct RoomIndexTag>;      // a room (ActivityData::rooms, Layout::rooms)

// A std::vector indexed by one index type only. vector() is the plain vector for code that
// works on all of it (the physics, which knows no objects or rooms).
template <class I, class T>
class IndexedVector {
 public:
  IndexedVector() = default;
  IndexedVector(size_t n, const T& value) : v_(n, value) {}

  // The vector's own reference types, so that IndexedVector<I, bool> works too.
  typename std::vector<T>::reference operator[](I i) { return v_[i.position()]; }
  typename std::vector<T>::const_reference operator[](I i) const { return v_[i.position()]; }
  // An index past the end is the one a push_back gets.
  I next() const { return I::at(v_.size()); }
  I push_back(T value) {
    v_.push_back(std::move(value));
    return I::at(v_.size() - 1);
  }
  bool contains(I i) const { return i.valid() && i.position() < v_.size(); }
  size_t size() const { return v_.size(); }
  bool empty() const { return v_.empty(); }
  void assign(size_t n, const T& value) { v_.assign(n, value); }
  void resize(size_t n) { v_.resize(n); }

  auto begin() { return v_.begin(); }
  auto end() { return v_.end(); }
  auto begin() const { return v_.begin(); }
  auto end() const { return v_.end(); }

  std::vector<T>& vector() { return v_; }
  const std::vector<T>& vector() const { return v_; }

 private:
  std::vector<T> v_;
};

// The positions of a container as indices: for (BodyIndex b : indices<BodyIndex>(bodies)).
template <class I>
struct IndexRange {
  size_t n;
  struct It {
    size_t k;
    I operator*() const { return I::at(k); }
    It& operator++() {
      ++k;
      return *this;
    }
    bool operator!=(const It& o) const { return k != o.k; }
  };
  It begin() const { return {0}; }
  It end() const { return {n}; }
};
template <class I, class C>
IndexRange<I> indices(const C& container) {
  return {container.size()};
}

}  // namespace lithe::simbody

#endif  // LITHE_PLUGINS_SIMULATOR_SIMBODY_INDEX_H_
