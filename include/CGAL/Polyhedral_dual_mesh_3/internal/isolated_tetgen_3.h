// Copyright (c) 2026 Polyhedral_dual_mesh_3 contributors.
// This file is part of CGAL (www.cgal.org)
//
// $URL$
// $Id$
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s)     : Polyhedral_dual_mesh_3 contributors

#ifndef CGAL_POLYHEDRAL_DUAL_MESH_3_INTERNAL_ISOLATED_TETGEN_3_H
#define CGAL_POLYHEDRAL_DUAL_MESH_3_INTERNAL_ISOLATED_TETGEN_3_H

// TetGen 1.5 (Debian's libtet) can abort on an assertion or crash on a valid piecewise
// linear complex whose segments it fails to recover: seen with the strips of Algorithm II
// near the walls of scanned models. Where fork() exists, it runs in a child process that
// sends its output back through a pipe, so that such a failure is an error the caller
// handles, not the end of the program.

#ifndef TETLIBRARY
#define TETLIBRARY
#endif
#include <tetgen.h>

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#if defined(__unix__) || defined(__APPLE__)
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>
#define CGAL_PDM3_FORK_TETGEN 1
#endif

namespace CGAL {
namespace Polyhedral_dual_meshes_3 {
namespace internal {

/// What TetGen gives back: points (x y z), tetrahedra (4 indices), boundary and
/// constrained faces (3 indices) with their facets' markers.
struct Tetgen_output
{
  std::vector<double> points;
  std::vector<int> tetrahedra, faces, face_markers;
};

inline void copy_tetgen_output(const tetgenio& out, Tetgen_output& r)
{
  r.points.assign(out.pointlist, out.pointlist + 3 * out.numberofpoints);
  r.tetrahedra.assign(out.tetrahedronlist, out.tetrahedronlist + 4 * out.numberoftetrahedra);
  r.faces.assign(out.trifacelist, out.trifacelist + 3 * out.numberoftrifaces);
  if(out.trifacemarkerlist) r.face_markers.assign(out.trifacemarkerlist, out.trifacemarkerlist + out.numberoftrifaces);
  else r.face_markers.assign(std::size_t(out.numberoftrifaces), 0);
}

#ifdef CGAL_PDM3_FORK_TETGEN
inline bool write_all(int fd, const void* data, std::size_t n)
{
  const char* p = static_cast<const char*>(data);
  while(n > 0) {
    const ssize_t k = ::write(fd, p, n);
    if(k <= 0) return false;
    p += k;
    n -= std::size_t(k);
  }
  return true;
}

template <class T>
bool write_array(int fd, const std::vector<T>& v)
{
  const std::uint64_t n = v.size();
  return write_all(fd, &n, sizeof n) && write_all(fd, v.data(), n * sizeof(T));
}

template <class T>
bool read_array(const std::string& buffer, std::size_t& at, std::vector<T>& v)
{
  std::uint64_t n = 0;
  if(buffer.size() - at < sizeof n) return false;
  std::memcpy(&n, buffer.data() + at, sizeof n);
  at += sizeof n;
  if((buffer.size() - at) / sizeof(T) < n) return false;
  v.resize(std::size_t(n));
  if(n > 0) std::memcpy(v.data(), buffer.data() + at, std::size_t(n) * sizeof(T));
  at += std::size_t(n) * sizeof(T);
  return true;
}
#endif

/// Runs `tetrahedralize(switches, in)`; false with `error` where TetGen reports an error,
/// aborts or crashes.
inline bool tetrahedralize_isolated(tetgenio& in, std::string switches, Tetgen_output& result, std::string& error)
{
#ifdef CGAL_PDM3_FORK_TETGEN
  int fds[2];
  if(::pipe(fds) != 0) { error = "no pipe for TetGen's child process"; return false; }
  const pid_t child = ::fork();
  if(child < 0) { ::close(fds[0]); ::close(fds[1]); error = "TetGen's child process could not start"; return false; }
  if(child == 0) {
    ::close(fds[0]);
    int status = 0;
    try {
      tetgenio out;
      tetrahedralize(&switches[0], &in, &out);
      Tetgen_output r;
      copy_tetgen_output(out, r);
      const bool ok = write_array(fds[1], r.points) && write_array(fds[1], r.tetrahedra) && write_array(fds[1], r.faces)
                      && write_array(fds[1], r.face_markers);
      status = ok ? 0 : 3;
    } catch(int code) {
      status = 10 + (code & 63);
    } catch(...) {
      status = 4;
    }
    ::close(fds[1]);
    ::_exit(status);
  }
  ::close(fds[1]);
  std::string buffer;
  char chunk[1 << 16];
  for(;;) {
    const ssize_t k = ::read(fds[0], chunk, sizeof chunk);
    if(k > 0) buffer.append(chunk, std::size_t(k));
    else if(k == 0 || errno != EINTR) break;
  }
  ::close(fds[0]);
  int status = 0;
  while(::waitpid(child, &status, 0) < 0 && errno == EINTR) {}
  if(WIFSIGNALED(status)) {
    error = std::string("TetGen crashed (signal ") + std::to_string(WTERMSIG(status)) + ")";
    return false;
  }
  if(!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    const int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    error = code >= 10 ? "TetGen gave up (its error " + std::to_string(code - 10) + ")"
                       : "TetGen failed (" + std::to_string(code) + ")";
    return false;
  }
  std::size_t at = 0;
  if(!read_array(buffer, at, result.points) || !read_array(buffer, at, result.tetrahedra)
     || !read_array(buffer, at, result.faces) || !read_array(buffer, at, result.face_markers)) {
    error = "TetGen's output was cut short";
    return false;
  }
  return true;
#else
  try {
    tetgenio out;
    tetrahedralize(&switches[0], &in, &out);
    copy_tetgen_output(out, result);
    return true;
  } catch(...) {
    error = "TetGen gave up";
    return false;
  }
#endif
}

} // namespace internal
} // namespace Polyhedral_dual_meshes_3
} // namespace CGAL

#endif // CGAL_POLYHEDRAL_DUAL_MESH_3_INTERNAL_ISOLATED_TETGEN_3_H
