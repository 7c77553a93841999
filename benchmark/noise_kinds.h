// Copyright (c) 2026 The Mesh_denoising authors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The benchmark's kinds of noise, by name, as the accuracy and repair_effect programs draw them.

#ifndef MESH_DENOISING_BENCHMARK_NOISE_KINDS_H
#define MESH_DENOISING_BENCHMARK_NOISE_KINDS_H

#include <CGAL/Mesh_denoising/add_noise.h>

#include <stdexcept>
#include <string>

// Adds the noise `kind` (gaussian, impulsive, normal or mixed) of `level` mean edge lengths to m,
// drawn from `seed`. Impulses move a tenth of the vertices; mixed is Gaussian noise of half the
// level in random directions, then impulses of the level along the normals (seed + 1000).
template <typename Mesh>
void add_benchmark_noise(Mesh& m, const std::string& kind, double level, unsigned long seed)
{
  namespace MD = CGAL::Mesh_denoising;
  if(kind == "gaussian")
    MD::add_noise(m, MD::Noise::gaussian, level, seed);
  else if(kind == "impulsive")
    MD::add_noise(m, MD::Noise::impulsive, level, seed, 0.1);
  else if(kind == "normal")
    MD::add_noise(m, MD::Noise::gaussian_normal, level, seed);
  else if(kind == "mixed")
  {
    MD::add_noise(m, MD::Noise::gaussian, 0.5 * level, seed);
    MD::add_noise(m, MD::Noise::impulsive, level, seed + 1000, 0.1);
  }
  else
    throw std::runtime_error("unknown noise " + kind);
}

#endif // MESH_DENOISING_BENCHMARK_NOISE_KINDS_H
