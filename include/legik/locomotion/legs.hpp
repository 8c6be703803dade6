// How many legs a robot has is data of its description, not of the code: every per-leg array of
// the locomotion layer holds up to kMaxLegs entries and carries its count, so a biped, a
// quadruped and a hexapod run the same code, and nothing on the control tick allocates.
#pragma once

#include "legik/config.hpp"

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <initializer_list>

namespace legik {

// The most legs any description may have (an octopod; a biped has 2, LittleDog 4, the hexapod 6).
inline constexpr int kMaxLegs = 8;

// A fixed-capacity vector: up to N values in place, with a size. Copying and resizing never
// allocate, so per-leg values pass through the tick by value. Indexing is unchecked, as Eigen's.
template <class T, int N>
class FixedVector {
 public:
  FixedVector() = default;
  explicit FixedVector(int size, const T& value = T()) : size_(size) { data_.fill(value); }
  FixedVector(std::initializer_list<T> values) {
    for (const T& v : values) data_[size_++] = v;
  }

  static constexpr int capacity() { return N; }
  int size() const { return size_; }
  bool empty() const { return size_ == 0; }
  // Precondition: 0 ≤ size ≤ N. New entries are `value`.
  void resize(int size, const T& value = T()) {
    for (int i = size_; i < size; ++i) data_[i] = value;
    size_ = size;
  }
  void clear() { size_ = 0; }
  // Precondition: size() < N.
  void push_back(const T& value) { data_[size_++] = value; }

  T& operator[](int i) { return data_[i]; }
  const T& operator[](int i) const { return data_[i]; }
  T* begin() { return data_.data(); }
  T* end() { return data_.data() + size_; }
  const T* begin() const { return data_.data(); }
  const T* end() const { return data_.data() + size_; }
  T& back() { return data_[size_ - 1]; }
  const T& back() const { return data_[size_ - 1]; }

 private:
  std::array<T, N> data_{};
  int size_ = 0;
};

// World positions of a robot's feet (foot centres), indexed by leg in the description's order.
using FootPositions = FixedVector<Eigen::Vector3d, kMaxLegs>;

// How a foot meets the ground. A point foot (no sole) is held at one point in stance (3 rows: its
// sphere's contact point) and carries one contact force. A flat foot (issue 21) is held whole (6
// rows: its frame's position and its link's orientation, the 6-D contact), and its contact
// forces act at its sole's points (the foot frame's coordinates, e.g. the sole's corners), which
// is where the inverse dynamics distributes them: their pushing forces keep the centre of pressure
// inside the sole.
struct GroundContact {
  static constexpr int kMaxSolePoints = 8;
  FixedVector<Eigen::Vector3d, kMaxSolePoints> sole;  // empty: a point foot
  bool flat() const { return !sole.empty(); }
  int stanceRows() const { return flat() ? 6 : 3; }
  int contactPoints() const { return flat() ? sole.size() : 1; }
};

// A set of legs (e.g. those in stance), as bits of a word: copying, testing and counting are
// single instructions.
class LegSet {
 public:
  LegSet() = default;
  // The legs 0 … count − 1.
  static LegSet all(int count) { return LegSet(count >= 32 ? ~0u : ((1u << count) - 1u)); }
  static LegSet single(int leg) { return LegSet(1u << leg); }

  bool contains(int leg) const { return (bits_ >> leg) & 1u; }
  void insert(int leg) { bits_ |= 1u << leg; }
  void erase(int leg) { bits_ &= ~(1u << leg); }
  void set(int leg, bool in) { in ? insert(leg) : erase(leg); }
  int count() const { return __builtin_popcount(bits_); }
  bool empty() const { return bits_ == 0; }
  // Whether every leg of `other` is in this set.
  bool includes(LegSet other) const { return (other.bits_ & ~bits_) == 0; }
  LegSet operator&(LegSet o) const { return LegSet(bits_ & o.bits_); }
  LegSet operator|(LegSet o) const { return LegSet(bits_ | o.bits_); }
  bool operator==(LegSet o) const { return bits_ == o.bits_; }
  bool operator!=(LegSet o) const { return bits_ != o.bits_; }
  std::uint32_t bits() const { return bits_; }

 private:
  explicit LegSet(std::uint32_t bits) : bits_(bits) {}
  std::uint32_t bits_ = 0;
};

}  // namespace legik
