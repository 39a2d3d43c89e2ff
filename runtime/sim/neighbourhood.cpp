// Neighbourhood graphs. The only translation unit that includes CGAL (slow to compile).
#include "runtime/sim/neighbourhood.h"

#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>
#include <CGAL/spatial_sort.h>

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
    DelaunayOrder fresh;
    trimmed_delaunay(x, y, cutoff, edges, fresh);
}

void trimmed_delaunay(const std::vector<double>& x, const std::vector<double>& y, double cutoff,
                      std::vector<std::pair<int, int>>& edges, DelaunayOrder& state) {
    edges.clear();
    // Kept between calls (one per thread): the simulator rebuilds the graph every step.
    thread_local std::vector<Kernel::Point_2> points;
    std::vector<std::size_t>& order = state.order;
    thread_local std::vector<Delaunay::Vertex_handle> vertex_of;
    points.clear();
    for (std::size_t i = 0; i < x.size(); ++i) {
        points.emplace_back(x[i], y[i]);
    }
    // Robots move little from one step to the next, so the order sorted a few steps ago is
    // still nearly spatial: inserting in it, each point located from the last one's face,
    // saves sorting every time. Re-sorted every 32 calls and whenever the count changes.
    // (The scratch buffers are per thread; they do not affect the result.)
    if (order.size() != points.size() || ++state.age >= 32) {
        order.resize(points.size());
        for (std::size_t i = 0; i < order.size(); ++i) {
            order[i] = i;
        }
        using Traits = CGAL::Spatial_sort_traits_adapter_2<
            Kernel, CGAL::Pointer_property_map<Kernel::Point_2>::const_type>;
        const std::vector<Kernel::Point_2>& sorted_by = points;
        CGAL::spatial_sort(order.begin(), order.end(), Traits(CGAL::make_property_map(sorted_by)));
        state.age = 0;
    }
    Delaunay triangulation;
    vertex_of.assign(x.size(), Delaunay::Vertex_handle());
    Delaunay::Face_handle hint;
    for (std::size_t i : order) {
        std::size_t before = triangulation.number_of_vertices();
        Delaunay::Vertex_handle v = triangulation.insert(points[i], hint);
        hint = v->face();
        if (triangulation.number_of_vertices() > before) { // else it coincides with a vertex
            v->info() = static_cast<int>(i);
            vertex_of[i] = v;
        }
    }
    const double limit = cutoff * cutoff;
    // Each finite edge once, in the triangulation's own memory order (the spatial insertion
    // order, so that neighbouring vertices are near in memory), then put in sorted order by
    // a counting sort on the first end and a small sort of each vertex's run.
    thread_local std::vector<std::pair<int, int>> found;
    thread_local std::vector<int> start;
    found.clear();
    for (auto e = triangulation.finite_edges_begin(); e != triangulation.finite_edges_end(); ++e) {
        Delaunay::Vertex_handle a = e->first->vertex(Delaunay::cw(e->second));
        Delaunay::Vertex_handle b = e->first->vertex(Delaunay::ccw(e->second));
        if (CGAL::squared_distance(a->point(), b->point()) <= limit) {
            found.push_back(ordered(a->info(), b->info()));
        }
    }
    start.assign(x.size() + 1, 0);
    for (const auto& e : found) {
        ++start[static_cast<std::size_t>(e.first) + 1];
    }
    for (std::size_t i = 0; i < x.size(); ++i) {
        start[i + 1] += start[i];
    }
    edges.resize(found.size());
    for (const auto& e : found) {
        edges[static_cast<std::size_t>(start[static_cast<std::size_t>(e.first)]++)] = e;
    }
    for (auto run = edges.begin(); run != edges.end();) {
        auto end =
            std::find_if(run, edges.end(), [&](const auto& e) { return e.first != run->first; });
        std::sort(run, end);
        run = end;
    }
    bool coincident = false;
    for (std::size_t i = 0; i < x.size(); ++i) {
        coincident = coincident || vertex_of[i] == Delaunay::Vertex_handle();
    }
    // A point that coincides with another is not a vertex of its own: join it to that one.
    if (coincident) {
        for (std::size_t i = 0; i < x.size(); ++i) {
            if (vertex_of[i] == Delaunay::Vertex_handle()) {
                auto v = triangulation.nearest_vertex(Kernel::Point_2(x[i], y[i]));
                edges.push_back(ordered(static_cast<int>(i), v->info()));
            }
        }
        std::sort(edges.begin(), edges.end());
    }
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
