#pragma once
// Small builders for hand-made OSG test geometry.
#include <initializer_list>

#include <osg/Array>
#include <osg/ref_ptr>

namespace camctl_test {

template <typename ArrayT>
ArrayT* makeArray(std::initializer_list<typename ArrayT::ElementDataType> values) {
  auto* array = new ArrayT;
  for (const auto& v : values) array->push_back(v);
  return array;
}

}  // namespace camctl_test
