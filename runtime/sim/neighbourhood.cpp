// Neighbourhood graphs. The only translation unit that includes CGAL (slow to compile).
#include "runtime/sim/neighbourhood.h"

#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace devo::sim {

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using VertexBase = CGAL::Triangulation_vertex_base_with_info_2<int, Kernel>;
using Data = CGAL::Triangulation_data_structure_2<VertexBase>;
using Delaunay = CGAL::Delaunay_triangulation_2<Kernel, Data>;

std::pair<int, int> ordered(int a, int b) {
    return a < b ? std::make_pair(a, b) : std::make_pair(b, a);
}

} // namespace

void trimmed_delaunay(const std::vector<double>& x, const std::vector<double>& y, double cutoff,
                      std::vector<std::pair<int, int>>& edges) {
    edges.clear();
    std::vector<std::pair<Kernel::Point_2, int>> points;
    points.reserve(x.size());
    for (std::size_t i = 0; i < x.size(); ++i) {
        points.emplace_back(Kernel::Point_2(x[i], y[i]), static_cast<int>(i));
    }
    Delaunay triangulation;
    triangulation.insert(points.begin(), points.end()); // spatially sorted insertion
    double limit = cutoff * cutoff;
    for (auto e = triangulation.finite_edges_begin(); e != triangulation.finite_edges_end(); ++e) {
        auto a = e->first->vertex(Delaunay::cw(e->second));
        auto b = e->first->vertex(Delaunay::ccw(e->second));
        if (CGAL::squared_distance(a->point(), b->point()) <= limit) {
            edges.push_back(ordered(a->info(), b->info()));
        }
    }
    // A point that coincides with another is not a vertex of its own: join it to that one.
    if (triangulation.number_of_vertices() < x.size()) {
        std::vector<bool> placed(x.size(), false);
        for (auto v = triangulation.finite_vertices_begin();
             v != triangulation.finite_vertices_end(); ++v) {
            placed[static_cast<std::size_t>(v->info())] = true;
        }
        for (std::size_t i = 0; i < x.size(); ++i) {
            if (!placed[i]) {
                auto v = triangulation.nearest_vertex(Kernel::Point_2(x[i], y[i]));
                edges.push_back(ordered(static_cast<int>(i), v->info()));
            }
        }
    }
    std::sort(edges.begin(), edges.end());
}

void unit_disk(const std::vector<double>& x, const std::vector<double>& y, double cutoff,
               std::vector<std::pair<int, int>>& edges) {
    edges.clear();
    if (x.empty() || cutoff <= 0) {
        return;
    }
    // A uniform grid of cutoff-sized cells: each point checks its own and the 8 around it.
    std::unordered_map<std::int64_t, std::vector<int>> cells;
    auto cell_of = [&](double v) { return static_cast<std::int64_t>(std::floor(v / cutoff)); };
    auto key = [](std::int64_t cx, std::int64_t cy) { return cx * 73856093LL ^ cy * 19349663LL; };
    for (std::size_t i = 0; i < x.size(); ++i) {
        cells[key(cell_of(x[i]), cell_of(y[i]))].push_back(static_cast<int>(i));
    }
    double limit = cutoff * cutoff;
    for (std::size_t i = 0; i < x.size(); ++i) {
        std::int64_t cx = cell_of(x[i]);
        std::int64_t cy = cell_of(y[i]);
        for (std::int64_t dx = -1; dx <= 1; ++dx) {
            for (std::int64_t dy = -1; dy <= 1; ++dy) {
                auto it = cells.find(key(cx + dx, cy + dy));
                if (it == cells.end()) {
                    continue;
                }
                for (int j : it->second) {
                    if (j <= static_cast<int>(i)) {
                        continue;
                    }
                    double ex = x[static_cast<std::size_t>(j)] - x[i];
                    double ey = y[static_cast<std::size_t>(j)] - y[i];
                    if (ex * ex + ey * ey <= limit) {
                        edges.emplace_back(static_cast<int>(i), j);
                    }
                }
            }
        }
    }
    std::sort(edges.begin(), edges.end());
    edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
}

} // namespace devo::sim
