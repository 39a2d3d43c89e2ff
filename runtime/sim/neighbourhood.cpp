// Neighbourhood graphs. The only translation unit that includes CGAL (slow to compile).
#include "runtime/sim/neighbourhood.h"

#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>
#include <CGAL/spatial_sort.h>

#include <algorithm>
#include <cmath>
#include <functional>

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

struct KeptTriangulation {
    Delaunay triangulation;
    std::vector<Delaunay::Vertex_handle> vertex_of; // per point; null if it coincided
    bool every_point_a_vertex = false;
};

void KeptTriangulationDeleter::operator()(KeptTriangulation* kept) const {
    delete kept;
}

namespace {

// Moves every vertex of `kept` to its point's new position and restores the Delaunay property.
// Where a face would turn clockwise or a hull corner reflex, its vertices stay where they were
// for now (until what is left is a triangulation: at worst the last one, all unmoved); Lawson's
// flips make that Delaunay, and the vertices left behind then move one by one. False (for a
// rebuild) if a point coincides with another, the hull winds round more than once, or more
// than half the vertices are left behind.
bool repair(KeptTriangulation& kept, const std::vector<double>& x, const std::vector<double>& y) {
    Delaunay& t = kept.triangulation;
    if (!kept.every_point_a_vertex || kept.vertex_of.size() != x.size() || t.dimension() != 2) {
        return false;
    }
    thread_local std::vector<Kernel::Point_2> before; // scratch, per thread
    thread_local std::vector<char> behind;
    before.resize(x.size());
    behind.assign(x.size(), 0);
    for (std::size_t i = 0; i < x.size(); ++i) {
        before[i] = kept.vertex_of[i]->point();
        kept.vertex_of[i]->set_point(Kernel::Point_2(x[i], y[i]));
    }
    const auto orientation = t.geom_traits().orientation_2_object();
    std::size_t left_behind = 0;
    auto leave_behind = [&](const Delaunay::Vertex_handle& v) {
        const auto i = static_cast<std::size_t>(v->info());
        if (behind[i] == 0) {
            behind[i] = 1;
            v->set_point(before[i]);
            ++left_behind;
            return true;
        }
        return false;
    };
    const Delaunay::Vertex_handle infinite = t.infinite_vertex();
    for (bool changed = true; changed;) {
        changed = false;
        for (auto f = t.finite_faces_begin(); f != t.finite_faces_end(); ++f) {
            if (orientation(f->vertex(0)->point(), f->vertex(1)->point(), f->vertex(2)->point()) !=
                CGAL::LEFT_TURN) {
                for (int k = 0; k < 3; ++k) {
                    changed = leave_behind(f->vertex(k)) || changed;
                }
            }
        }
        // Each hull edge a -> b (the finite side of an infinite face) with the next, b -> c: the
        // hull runs clockwise, so a left turn is a reflex corner.
        auto face = t.incident_faces(infinite);
        const auto first = face;
        do {
            const int i = face->index(infinite);
            const Delaunay::Face_handle next = face->neighbor(Delaunay::ccw(i));
            const int j = next->index(infinite);
            const Delaunay::Vertex_handle a = face->vertex(Delaunay::ccw(i));
            const Delaunay::Vertex_handle b = face->vertex(Delaunay::cw(i));
            const Delaunay::Vertex_handle c = next->vertex(Delaunay::cw(j));
            if (orientation(a->point(), b->point(), c->point()) == CGAL::LEFT_TURN) {
                changed = leave_behind(a) || changed;
                changed = leave_behind(b) || changed;
                changed = leave_behind(c) || changed;
            }
        } while (++face != first);
        if (left_behind > x.size() / 2) {
            return false; // moving so many one by one costs more than a rebuild
        }
    }
    // A hull with no reflex corner may still wind round more than once, its edges folded over
    // each other (points clamped onto a wall slide past each other along it). It winds once if
    // it turns from rising to falling (in y, exactly) at one corner only; otherwise a rebuild.
    {
        int turns_down = 0;
        int last_rise = 0; // the sign of the last edge's dy that was not 0
        int first_rise = 0;
        auto face = t.incident_faces(infinite);
        const auto first = face;
        do {
            const int i = face->index(infinite);
            const double from = face->vertex(Delaunay::ccw(i))->point().y();
            const double to = face->vertex(Delaunay::cw(i))->point().y();
            const int rise = (to > from) - (to < from);
            if (rise != 0) {
                turns_down += last_rise > 0 && rise < 0;
                last_rise = rise;
                first_rise = first_rise == 0 ? rise : first_rise;
            }
        } while (++face != first);
        turns_down += last_rise > 0 && first_rise < 0;
        if (turns_down != 1) {
            return false;
        }
    }
    // Lawson's flips: an edge whose far vertex is inside the circle of the face across it is
    // flipped, and the edges of both new faces are checked again. CGAL's in-circle test with
    // its symbolic perturbation, as its insertion uses: the result is the one Delaunay
    // triangulation CGAL builds.
    thread_local std::vector<std::pair<Delaunay::Face_handle, int>> stack;
    stack.clear();
    // Every edge once, from the face at the lower address (the test is the same from either
    // side: the same four points); edges of the hull are never flipped.
    for (auto f = t.finite_faces_begin(); f != t.finite_faces_end(); ++f) {
        for (int i = 0; i < 3; ++i) {
            const Delaunay::Face_handle n = f->neighbor(i);
            if (std::less<const void*>{}(&*f, &*n) && !t.is_infinite(n)) {
                stack.emplace_back(f, i);
            }
        }
    }
    auto flip_until_delaunay = [&] {
        while (!stack.empty()) {
            auto [f, i] = stack.back();
            stack.pop_back();
            const Delaunay::Face_handle n = f->neighbor(i);
            if (t.is_infinite(f) || t.is_infinite(n) ||
                t.side_of_oriented_circle(n, f->vertex(i)->point(), true) !=
                    CGAL::ON_POSITIVE_SIDE) {
                continue;
            }
            t.flip(f, i);
            for (int k = 0; k < 3; ++k) {
                stack.emplace_back(f, k);
                stack.emplace_back(n, k);
            }
        }
    };
    flip_until_delaunay();
    // Most vertices left behind were only corners of a face that another corner turned. Each
    // is moved again now if none of its faces turns (an interior vertex: its faces then still
    // tile the same polygon), and flips mend the edges of its faces, the only ones whose circle
    // the move can fill. The rest CGAL moves, each a removal and an insertion.
    for (std::size_t i = 0; i < x.size() && left_behind > 0; ++i) {
        if (behind[i] == 0) {
            continue;
        }
        const Delaunay::Vertex_handle v = kept.vertex_of[i];
        const Kernel::Point_2 was = v->point();
        v->set_point(Kernel::Point_2(x[i], y[i]));
        const Delaunay::Face_circulator first_face = t.incident_faces(v);
        Delaunay::Face_circulator face = first_face;
        bool stays = true;
        do {
            stays = !t.is_infinite(face) &&
                    orientation(face->vertex(0)->point(), face->vertex(1)->point(),
                                face->vertex(2)->point()) == CGAL::LEFT_TURN;
        } while (stays && ++face != first_face);
        if (!stays) {
            v->set_point(was);
            continue;
        }
        behind[i] = 0;
        --left_behind;
        do {
            for (int k = 0; k < 3; ++k) {
                stack.emplace_back(face, k);
            }
        } while (++face != first_face);
        flip_until_delaunay();
    }
    for (std::size_t i = 0; i < x.size() && left_behind > 0; ++i) {
        if (behind[i] != 0) {
            const Delaunay::Vertex_handle v = kept.vertex_of[i];
            if (t.move_if_no_collision(v, Kernel::Point_2(x[i], y[i])) != v) {
                return false; // it coincides with another point
            }
        }
    }
    return true;
}

} // namespace

namespace {

// Builds `kept` anew from the points, inserting them in `state`'s spatial order.
void build(KeptTriangulation& kept, const std::vector<double>& x, const std::vector<double>& y,
           DelaunayState& state) {
    // Kept between calls (one per thread): the simulator rebuilds the graph every step.
    thread_local std::vector<Kernel::Point_2> points;
    std::vector<std::size_t>& order = state.order;
    points.clear();
    for (std::size_t i = 0; i < x.size(); ++i) {
        points.emplace_back(x[i], y[i]);
    }
    // Robots move little from one step to the next, so the order sorted a few builds ago is
    // still nearly spatial: inserting in it, each point located from the last one's face,
    // saves sorting every time. Re-sorted every 32 builds and whenever the count changes.
    // (The scratch buffer is per thread; it does not affect the result.)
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
    Delaunay& triangulation = kept.triangulation;
    triangulation.clear();
    kept.vertex_of.assign(x.size(), Delaunay::Vertex_handle());
    kept.every_point_a_vertex = true;
    Delaunay::Face_handle hint;
    for (std::size_t i : order) {
        std::size_t before = triangulation.number_of_vertices();
        Delaunay::Vertex_handle v = triangulation.insert(points[i], hint);
        hint = v->face();
        if (triangulation.number_of_vertices() > before) {
            v->info() = static_cast<int>(i);
            kept.vertex_of[i] = v;
        } else {
            // It coincides with a vertex: the vertex stands for the lowest id of the points
            // there, whatever the order they came in (trimmed_delaunay joins the others to it).
            kept.every_point_a_vertex = false;
            const auto held = static_cast<std::size_t>(v->info());
            if (i < held) {
                kept.vertex_of[held] = Delaunay::Vertex_handle();
                v->info() = static_cast<int>(i);
                kept.vertex_of[i] = v;
            }
        }
    }
}

} // namespace

void trimmed_delaunay(const std::vector<double>& x, const std::vector<double>& y, double cutoff,
                      std::vector<std::pair<int, int>>& edges) {
    DelaunayState fresh;
    trimmed_delaunay(x, y, cutoff, edges, fresh);
}

void trimmed_delaunay(const std::vector<double>& x, const std::vector<double>& y, double cutoff,
                      std::vector<std::pair<int, int>>& edges, DelaunayState& state) {
    edges.clear();
    if (!state.kept) {
        state.kept.reset(new KeptTriangulation);
    }
    KeptTriangulation& kept = *state.kept;
    if (repair(kept, x, y)) {
        ++state.repairs;
    } else {
        ++state.rebuilds;
        build(kept, x, y, state);
    }
    const Delaunay& triangulation = kept.triangulation;
    const std::vector<Delaunay::Vertex_handle>& vertex_of = kept.vertex_of;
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

} // namespace devo::sim
