// Spatial numbering of the grains, for memory locality of the DEM's force loop.
//
// The DEM keys everything by particle index and sums each grain's forces over its partners in
// ascending index; when neighbours are far apart in the index they are far apart in memory,
// and a step in gs-pack's shuffled placement order runs ~1.4x slower than in spatial order on
// the 7770-grain paper bed and several-fold slower at 10^5-10^6 grains (bench/PROFILE.md,
// "Locality"). The DEM never reorders
// particles itself (indices are stable for a System's lifetime, dem/state.hpp), so the scene
// tools renumber the bed where its grains have moved: gs-pack after placing them, gs-relax
// after the pour. The grains stay where they are; only their indices change.
//
// Order: column-major over x-columns of width 2 R_max (column c = floor((x - x0) / 2 R_max)),
// within a column by y, then x, then id, then the old index. A grain's neighbours (closer than
// 2 R_max + skin) are in its own or an adjacent column, and within a column they are the
// grains of similar y, so a contact's two grains are a few dozen indices apart. The order is
// a function of the grains' positions and labels only, not of their current numbering:
// renumbering a renumbered scene is the identity, and the same bed always gets the same
// numbering.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "scene/scene.hpp"

namespace gs::scene {

// The spatial order of disks at (x, y) labelled id: order[q] is the index of the disk that
// goes to position q (new index q <- old index order[q]). Columns of width `column` [m] start
// at x0. UsageError if the arrays differ in length, column is not finite and > 0, or a
// position is not finite.
std::vector<std::size_t> spatial_order(const std::vector<double>& x, const std::vector<double>& y,
                                       const std::vector<std::int64_t>& id, double x0,
                                       double column);

// Renumbers the grains of `s` by `order` (new index q <- old index order[q]; a permutation of
// 0 .. n-1, else UsageError): every per-particle column moves with its grain (position,
// velocity, spin, the forces of the last evaluation, radius, mass, inertia, type, frozen,
// and the `id` label, so files still name the same grain), and the contact history follows
// its contact (a pair record is re-keyed to the new indices, kept with a < b, its tangential
// displacement negated when the pair's order flips, since it belongs to the lower index; a
// wall record is re-keyed to the grain's new index). The System is rebuilt with everything
// else unchanged (box, config, materials, walls, bodies and their callbacks, time, step) and
// set up keeping the stored forces, like a state file read back: the next step continues
// from the same state under the new labels.
void renumber(Scene& s, const std::vector<std::size_t>& order);

// Renumbers `s` in spatial order (columns of width 2 R_max from the box's x0); returns the
// order applied (order[q] = old index of the grain now at index q).
std::vector<std::size_t> renumber_spatially(Scene& s);

}  // namespace gs::scene
