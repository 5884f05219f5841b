// Eigen's matrix products in an order that does not depend on the CPU.
#pragma once

namespace skyweave {

// Eigen cuts the inner dimension of a matrix product (and of the blocked Cholesky and triangular
// solves) into blocks sized from the CPU's caches, read by cpuid on first use (48 KiB of L1 data
// cache on one CPU, 32 KiB on many others): a block boundary changes the order of the sums, so a
// product wider than a block would round differently on another CPU. This fixes the sizes, so the
// order is a function of the shapes alone. Eigen keeps them in a process-wide variable: the first
// call sets them, later ones do nothing. Called by the Mlp and the GaussianProcess constructors.
void use_fixed_product_blocking();

}  // namespace skyweave
