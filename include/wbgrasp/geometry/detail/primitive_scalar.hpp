// wbgrasp: the scalar of a primitive shape or of a primitive variant (private helper of the
// geometry queries, so that they can take points as non-deduced Vec3<S> and accept Eigen
// expressions).
#pragma once

#include "wbgrasp/concepts/shape.hpp"
#include "wbgrasp/geometry/object_model.hpp"

namespace wbgrasp::detail {

template <class T>
struct primitive_scalar {};
template <class T>
requires ConvexShape<T>
struct primitive_scalar<T> {
  using type = shape_scalar_t<T>;
};
template <Scalar S>
struct primitive_scalar<PrimitiveTpl<S>> {
  using type = S;
};
template <class T>
using primitive_scalar_t = typename primitive_scalar<T>::type;

}  // namespace wbgrasp::detail
