// Copyright (c) 2026 Polyhedral_dual_mesh_3 contributors.
// This file is part of CGAL (www.cgal.org)
//
// $URL$
// $Id$
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s)     : Polyhedral_dual_mesh_3 contributors

#ifndef CGAL_POLYHEDRAL_DUAL_MESH_3_INTERNAL_PARALLEL_3_H
#define CGAL_POLYHEDRAL_DUAL_MESH_3_INTERNAL_PARALLEL_3_H

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_invoke.h>
#include <tbb/parallel_sort.h>
#include <tbb/task_arena.h>
#endif

#include <algorithm>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Polyhedral_dual_meshes_3 {
namespace internal {

// Work on `threads` threads (with TBB; 1 sequential, 0 all cores). Each task writes
// its own output, so that results do not depend on the number of threads.

/// Runs `parallel()` in an arena of `threads` threads and returns true, or returns
/// false (one thread, or no TBB): the caller then does the work in sequence.
template <class F>
bool in_arena(int threads, const F& parallel)
{
#ifdef CGAL_LINKED_WITH_TBB
  if(threads != 1) {
    tbb::task_arena arena(threads > 0 ? threads : tbb::task_arena::automatic);
    arena.execute(parallel);
    return true;
  }
#endif
  (void)threads;
  (void)parallel;
  return false;
}

/// fn(0), ..., fn(n - 1), on `threads` threads, `grain` indices per task at least.
template <class Fn>
void for_each_index(int threads, std::size_t n, const Fn& fn, std::size_t grain = 1)
{
  if(in_arena(threads, [&] {
#ifdef CGAL_LINKED_WITH_TBB
       tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, grain), [&](const tbb::blocked_range<std::size_t>& r) {
         for(std::size_t i = r.begin(); i < r.end(); ++i) fn(i);
       });
#endif
     }))
    return;
  for(std::size_t i = 0; i < n; ++i) fn(i);
}

/// The outputs of `fn(i, out)` for i in [0, n), appended to `out` in the order of i:
/// blocks of `block` indices, each into its own vector, on `threads` threads.
template <class T, class Fn>
void collect_in_order(int threads, std::size_t n, std::size_t block, const Fn& fn, std::vector<T>& out)
{
  const std::size_t blocks = (n + block - 1) / block;
  std::vector<std::vector<T> > parts(blocks);
  for_each_index(threads, blocks, [&](std::size_t b) {
    for(std::size_t i = b * block; i < std::min(n, (b + 1) * block); ++i) fn(i, parts[b]);
  });
  std::size_t total = out.size();
  for(const auto& p : parts) total += p.size();
  if(total > out.capacity()) out.reserve(std::max(total, 2 * out.capacity()));     // amortised over calls
  for(auto& p : parts) {
    out.insert(out.end(), p.begin(), p.end());
    std::vector<T>().swap(p);
  }
}

/// f() and g() at once, on two threads if `threads` allows.
template <class F, class G>
void run_both(int threads, const F& f, const G& g)
{
  if(in_arena(threads, [&] {
#ifdef CGAL_LINKED_WITH_TBB
       tbb::parallel_invoke(f, g);
#endif
     }))
    return;
  f();
  g();
}

/// Sorts with `threads` threads; the elements must be distinct, so that the result
/// does not depend on the threads.
template <class Vector>
void parallel_sort(int threads, Vector& v)
{
  if(in_arena(threads, [&] {
#ifdef CGAL_LINKED_WITH_TBB
       tbb::parallel_sort(v.begin(), v.end());
#endif
     }))
    return;
  std::sort(v.begin(), v.end());
}

} // namespace internal
} // namespace Polyhedral_dual_meshes_3
} // namespace CGAL

#endif // CGAL_POLYHEDRAL_DUAL_MESH_3_INTERNAL_PARALLEL_3_H
