// Copyright (c) 2026 Polyhedral_dual_mesh_3 contributors.
// This file is part of CGAL (www.cgal.org)
//
// $URL$
// $Id$
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s)     : Polyhedral_dual_mesh_3 contributors

#ifndef CGAL_POLYHEDRAL_DUAL_MESH_3_INTERNAL_HUGE_PAGE_ALLOCATOR_H
#define CGAL_POLYHEDRAL_DUAL_MESH_3_INTERNAL_HUGE_PAGE_ALLOCATOR_H

#include <cstddef>
#include <cstdint>
#include <memory>
#include <new>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace CGAL {
namespace Polyhedral_dual_meshes_3 {
namespace internal {

/// An allocator for the big arrays of the dual (a few per mesh, each up to
/// hundreds of MB): on Linux, a block of at least 4 MB is mapped on its own,
/// aligned to 2 MB and offered to the kernel's transparent huge pages, so that
/// filling it takes one page fault per 2 MB rather than per 4 kB (where THP is
/// off, it gets ordinary pages). Smaller blocks, and other systems, use
/// `std::allocator`.
template <class T>
struct Huge_page_allocator
{
  typedef T value_type;

  Huge_page_allocator() = default;
  template <class U>
  Huge_page_allocator(const Huge_page_allocator<U>&) {}

  T* allocate(std::size_t n)
  {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    if(n > max_elements()) throw std::bad_array_new_length();
    const std::size_t bytes = n * sizeof(T);
    if(bytes >= threshold) {
      const std::size_t size = rounded(bytes);
      void* p = mmap(nullptr, size + huge, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
      if(p == MAP_FAILED) throw std::bad_alloc();
      const std::uintptr_t start = reinterpret_cast<std::uintptr_t>(p);
      const std::uintptr_t aligned = (start + huge - 1) & ~std::uintptr_t(huge - 1);
      if(aligned > start) munmap(p, aligned - start);                       // the slack before
      if(start + huge > aligned) munmap(reinterpret_cast<void*>(aligned + size), start + huge - aligned);   // and after
      madvise(reinterpret_cast<void*>(aligned), size, MADV_HUGEPAGE);       // a hint: ignored where THP is off
      return reinterpret_cast<T*>(aligned);
    }
#endif
    return std::allocator<T>().allocate(n);
  }

  void deallocate(T* p, std::size_t n)
  {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    if(n * sizeof(T) >= threshold) { munmap(p, rounded(n * sizeof(T))); return; }
#endif
    std::allocator<T>().deallocate(p, n);
  }

  template <class U>
  bool operator==(const Huge_page_allocator<U>&) const { return true; }
  template <class U>
  bool operator!=(const Huge_page_allocator<U>&) const { return false; }

private:
  static constexpr std::size_t huge = std::size_t(1) << 21;       // 2 MB
  static constexpr std::size_t threshold = std::size_t(1) << 22;  // 4 MB
  static std::size_t rounded(std::size_t bytes) { return (bytes + huge - 1) & ~(huge - 1); }
  static std::size_t max_elements() { return (~std::size_t(0) - 2 * huge) / sizeof(T); }
};

/// A `std::vector` of the dual's big arrays.
template <class T>
using Big_vector = std::vector<T, Huge_page_allocator<T> >;

} // namespace internal
} // namespace Polyhedral_dual_meshes_3
} // namespace CGAL

#endif // CGAL_POLYHEDRAL_DUAL_MESH_3_INTERNAL_HUGE_PAGE_ALLOCATOR_H
