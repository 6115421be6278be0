#include "exponential_map.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <utility>

#include "face_selection.h"

namespace texstitch::internal {

namespace {

constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();

glm::dvec3 dvec(const glm::vec3& v) {
    return glm::dvec3(v);
}

// Any unit vector perpendicular to unit n.
glm::dvec3 perpendicular(const glm::dvec3& n) {
    const glm::dvec3 a = std::fabs(n.x) < 0.6 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
    return glm::normalize(glm::cross(n, a));
}

// The tangent vector e at unit normal `from` moved to unit normal `to` by the smallest rotation
// taking `from` to `to`. Requires e perpendicular to `from` and from . to >= 0.
glm::dvec3 transport(const glm::dvec3& e, const glm::dvec3& from, const glm::dvec3& to) {
    return e - (glm::dot(to, e) / (1.0 + glm::dot(from, to))) * (from + to);
}

// The vector from a point with unit normal n to a point `d` away, laid into the tangent plane at
// its own length: the first-order log map there. Zero when d runs along n.
glm::dvec3 tangent_step(const glm::dvec3& d, const glm::dvec3& n) {
    const glm::dvec3 t = d - glm::dot(d, n) * n;
    const double lt = glm::length(t), ld = glm::length(d);
    return lt > 1e-12 * ld ? t * (ld / lt) : glm::dvec3(0.0);
}

// Möller-Trumbore, both sides. Returns the ray parameter or a negative value.
double intersect(const glm::dvec3& o, const glm::dvec3& dir, const glm::dvec3& a,
                 const glm::dvec3& b, const glm::dvec3& c, glm::dvec3* bary) {
    const glm::dvec3 e1 = b - a, e2 = c - a;
    const glm::dvec3 p = glm::cross(dir, e2);
    const double det = glm::dot(e1, p);
    if (std::fabs(det) <= 1e-14 * glm::length(e1) * glm::length(e2)) return -1.0;  // edge-on
    const double inv = 1.0 / det;
    const glm::dvec3 s = o - a;
    const double u = glm::dot(s, p) * inv;
    constexpr double kEdge = 1e-9;  // a ray down a shared edge meets both triangles
    if (u < -kEdge || u > 1.0 + kEdge) return -1.0;
    const glm::dvec3 q = glm::cross(s, e1);
    const double v = glm::dot(dir, q) * inv;
    if (v < -kEdge || u + v > 1.0 + kEdge) return -1.0;
    const double r = glm::dot(e2, q) * inv;
    *bary = glm::dvec3(1.0 - u - v, u, v);
    return r;
}

// A vertex of the propagation, by region-local index; 128 bytes, two cache lines.
struct FrontVertex {
    enum State : std::uint8_t { Waiting, Seed, Fixed };
    std::uint32_t global = 0;  // welded vertex
    State state = Waiting;
    // While Waiting, weighted sums of the candidates that agree with the first one (which came
    // from the nearest fixed neighbour: its coordinates, and its edge's length); when Fixed or
    // Seed, their means: coordinates, frame x axis, the Jacobi field G(r) of the radial
    // geodesics and its derivative G'(r).
    double w = 0.0;
    glm::dvec2 xy{0.0};
    glm::dvec3 e{0.0};
    double jacobi = 0.0, djacobi = 0.0;
    glm::dvec3 n{0.0};  // the oriented normal: the first candidate's neighbour's sets the side
    glm::dvec2 first_xy{0.0};
    double first_length = -1.0;
    double key = 0.0;  // |xy / w|, the heap key
};

struct Region {
    std::vector<std::uint32_t> faces;  // connected triangles meeting the box, ascending
    std::vector<std::uint8_t> in;      // per triangle: 1 when in `faces`
    double longest_edge = 0.0;
};

// Triangles meeting the box: the cheap bounds test against the box's scene bounds, then the
// exact one in box space.
std::vector<std::uint8_t> faces_meeting_box(const WeldedSurface& s, const BoxFrame& box) {
    std::vector<std::uint8_t> meets(s.triangle_count, 0);
    glm::vec3 lo, hi;
    box.world_bounds(&lo, &hi);
    for (std::size_t t = 0; t < s.triangle_count; ++t) {
        // Non-finite corners leave face_min > face_max, which no box overlaps.
        const glm::vec3 &tlo = s.face_min[t], &thi = s.face_max[t];
        if (tlo.x > hi.x || thi.x < lo.x || tlo.y > hi.y || thi.y < lo.y || tlo.z > hi.z ||
            thi.z < lo.z || tlo.x > thi.x)
            continue;
        const glm::vec3& a = s.positions[s.corner_vertex[t * 3]];
        const glm::vec3& b = s.positions[s.corner_vertex[t * 3 + 1]];
        const glm::vec3& c = s.positions[s.corner_vertex[t * 3 + 2]];
        const glm::vec3 pa = box.box_from_world(a), pb = box.box_from_world(b),
                        pc = box.box_from_world(c);
        meets[t] = (box.contains(pa) && box.contains(pb) && box.contains(pc)) ||
                           triangle_overlaps_box(pa, pb, pc, box.half)
                       ? 1
                       : 0;
    }
    return meets;
}

// Breadth-first over triangles sharing a welded edge, among those that meet the box, from `seed`.
Region connected_region(const WeldedSurface& s, const std::vector<std::uint8_t>& meets,
                        std::uint32_t seed) {
    Region r;
    r.in.assign(s.triangle_count, 0);
    std::vector<std::uint32_t> queue{seed};
    r.in[seed] = 1;
    for (std::size_t head = 0; head < queue.size(); ++head) {
        const std::uint32_t t = queue[head];
        const std::uint32_t* c = &s.corner_vertex[t * 3];
        for (int k = 0; k < 3; ++k) {
            const glm::dvec3 d = dvec(s.positions[c[k]]) - dvec(s.positions[c[(k + 1) % 3]]);
            r.longest_edge = std::max(r.longest_edge, glm::dot(d, d));
        }
        for (std::uint32_t i = s.face_neighbour_begin[t]; i < s.face_neighbour_begin[t + 1]; ++i) {
            const std::uint32_t o = s.face_neighbours[i];
            if (r.in[o] || !meets[o]) continue;
            r.in[o] = 1;
            queue.push_back(o);
        }
    }
    r.longest_edge = std::sqrt(r.longest_edge);
    // Ascending without a sort: the marks, in triangle order.
    r.faces.reserve(queue.size());
    for (std::size_t t = 0; t < s.triangle_count; ++t)
        if (r.in[t]) r.faces.push_back(static_cast<std::uint32_t>(t));
    return r;
}

// The discrete exponential map over the region's edges.
class Propagation {
  public:
    Propagation(const WeldedSurface& s, const Region& region, double reach)
        : s_(s), region_(region), reach_(reach), local_(s.vertex_count(), kNone) {
        front_.reserve(region.faces.size() / 2 + 16);
    }

    // Fixes the anchor triangle's corners straight from the anchor, reading each corner's offset
    // in the triangle's plane with the anchor frame turned into it.
    void seed(const WrapFrame& f, std::uint32_t triangle) {
        const glm::dvec3 o = dvec(f.origin), z = dvec(f.z);
        glm::dvec3 nf = dvec(s_.face_normals[triangle]);
        if (glm::dot(nf, z) < 0.0) nf = -nf;
        const glm::dvec3 ef = transport(dvec(f.x), z, nf), ff = glm::cross(nf, ef);
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t g = s_.corner_vertex[triangle * 3 + static_cast<std::size_t>(k)];
            FrontVertex& v = front_[local(g)];
            if (v.state == FrontVertex::Seed) continue;
            const glm::dvec3 d = dvec(s_.positions[g]) - o;
            v.state = FrontVertex::Seed;
            v.xy = glm::dvec2(glm::dot(d, ef), glm::dot(d, ff));
            v.n = oriented_normal(g, nf);
            v.e = frame_axis(transport(ef, nf, v.n), v.n);
            v.jacobi = glm::length(v.xy);
            v.djacobi = 1.0;
            v.key = v.jacobi;
            heap_.push({static_cast<float>(v.key), local_[g]});
        }
    }

    // Pops vertices nearest first. A vertex's key may grow after it was queued (a later
    // neighbour's candidate); such an entry is queued again at the current key when it pops.
    void run() {
        while (!heap_.empty()) {
            const auto [key, i] = heap_.top();  // NOLINT: copies, before pop()
            heap_.pop();
            FrontVertex& v = front_[i];
            if (v.state == FrontVertex::Fixed) continue;
            if (key < static_cast<float>(v.key)) {
                heap_.push({static_cast<float>(v.key), i});
                continue;
            }
            if (v.state == FrontVertex::Waiting) fix(v);
            v.state = FrontVertex::Fixed;
            if (glm::length(v.xy) <= reach_) spread(i);
        }
    }

    // Writes the coordinates of the fixed vertices, and into side[v] whether the propagation
    // turned the welded normal round there (-1) or not (1); returns their count.
    std::size_t write(WrapMap* out, std::vector<std::int8_t>* side) const {
        std::size_t reached = 0;
        for (const FrontVertex& v : front_) {
            if (v.state != FrontVertex::Fixed) continue;
            out->vertex_xy[v.global] = glm::vec2(v.xy);
            out->vertex_reached[v.global] = 1;
            (*side)[v.global] = glm::dot(v.n, dvec(s_.normals[v.global])) < 0.0 ? -1 : 1;
            ++reached;
        }
        return reached;
    }

  private:
    // One fixed vertex's candidate for a neighbour, averaged over the region's faces on their
    // common edge.
    struct Candidate {
        std::uint32_t q;
        glm::dvec2 step{0.0};  // the edge in the anchor frame's coordinates
        glm::dvec3 e{0.0};     // the frame's x axis carried to q
        int faces = 0;
    };

    std::uint32_t local(std::uint32_t g) {
        if (local_[g] == kNone) {
            local_[g] = static_cast<std::uint32_t>(front_.size());
            front_.emplace_back();
            front_.back().global = g;
        }
        return local_[g];
    }

    // The welded vertex normal, turned to agree with `towards`; `towards` where it has none.
    glm::dvec3 oriented_normal(std::uint32_t g, const glm::dvec3& towards) const {
        const glm::dvec3 n = dvec(s_.normals[g]);
        if (glm::dot(n, n) == 0.0) return towards;
        return glm::dot(n, towards) < 0.0 ? -n : n;
    }

    // e made tangent at unit n and unit length.
    static glm::dvec3 frame_axis(const glm::dvec3& e, const glm::dvec3& n) {
        const glm::dvec3 t = e - glm::dot(e, n) * n;
        const double len = glm::length(t);
        return len > 1e-12 ? t / len : perpendicular(n);
    }

    // The upwind average of the agreeing candidates fixed neighbours gave v.
    static void fix(FrontVertex& v) {
        v.xy /= v.w;
        v.jacobi /= v.w;
        v.djacobi /= v.w;
        v.e = frame_axis(v.e, v.n);
    }

    // Gives every waiting neighbour of fixed vertex p, through the region's faces, p's candidate:
    // the edge read in each face's plane with p's frame turned into it, the frame carried on
    // through the face to the neighbour (vertex normal -> face normal -> vertex normal).
    void spread(std::uint32_t p) {
        const std::uint32_t gp = front_[p].global;
        const glm::dvec3 pp = dvec(s_.positions[gp]);
        const glm::dvec3 np = front_[p].n, ep = front_[p].e;
        candidates_.clear();
        for (std::uint32_t i = s_.vertex_face_begin[gp]; i < s_.vertex_face_begin[gp + 1]; ++i) {
            const std::uint32_t t = s_.vertex_faces[i];
            if (!region_.in[t]) continue;
            const std::uint32_t* corner = &s_.corner_vertex[t * 3];
            bool waiting = false;
            for (int k = 0; k < 3; ++k) {
                waiting = waiting || (corner[k] != gp &&
                                      (local_[corner[k]] == kNone ||
                                       front_[local_[corner[k]]].state == FrontVertex::Waiting));
            }
            if (!waiting) continue;
            const bool flat = !s_.degenerate(t);
            glm::dvec3 nf = dvec(s_.face_normals[t]);
            if (glm::dot(nf, np) < 0.0) nf = -nf;
            const glm::dvec3 ef = flat ? transport(ep, np, nf) : ep;
            const glm::dvec3 ff = glm::cross(flat ? nf : np, ef);
            for (int k = 0; k < 3; ++k) {
                const std::uint32_t gq = corner[k];
                if (gq == gp) continue;
                const std::uint32_t q = local(gq);
                if (front_[q].state != FrontVertex::Waiting) continue;
                auto c = std::find_if(candidates_.begin(), candidates_.end(),
                                      [q](const Candidate& x) { return x.q == q; });
                if (c == candidates_.end()) c = candidates_.insert(c, Candidate{q});
                if (!flat) continue;  // counted only if no flat face has the edge
                const glm::dvec3 d = dvec(s_.positions[gq]) - pp;
                c->step += glm::dvec2(glm::dot(d, ef), glm::dot(d, ff));
                c->e += transport(ef, nf, oriented_normal(gq, nf));
                ++c->faces;
            }
        }
        for (Candidate& c : candidates_) {
            const std::uint32_t gq = front_[c.q].global;
            const glm::dvec3 d = dvec(s_.positions[gq]) - pp;
            if (c.faces == 0) {  // only degenerate faces on this edge: the tangent plane at p
                const glm::dvec3 step = tangent_step(d, np);
                c.step = glm::dvec2(glm::dot(step, ep), glm::dot(step, glm::cross(np, ep)));
                c.e = transport(ep, np, oriented_normal(gq, np));
                c.faces = 1;
            }
            offer(front_[p], c.q, c.step / static_cast<double>(c.faces), c.e, glm::length(d));
        }
    }

    // Adds p's candidate for q: `step` is the edge p -> q in the anchor frame's coordinates (read
    // with p's frame), `e` the frame's x axis carried to q, `length` the edge's length.
    //
    // In geodesic polar coordinates (r, phi) the metric is dr^2 + G(r)^2 dphi^2, where G solves
    // the Jacobi equation G'' = -K G, G(0) = 0, G'(0) = 1 (K: Gaussian curvature). The map
    // (x, y) = r (cos phi, sin phi) is therefore no isometry off a plane: a step s_t across the
    // radial direction moves the map by s_t r / G, and lengthens r by s_t^2 G' / (2 G) rather
    // than the (s_t r / G)^2 / (2 r) a straight step in the map would. And a frame carried along
    // an edge turns against the radially transported one by (1 - G') dphi. Plain DEM ignores all
    // three (G = r, G' = 1, exact on a plane); here G and G' travel with the front, integrated
    // with the curvature the mesh's angle defects give, and correct the step and the frame. On
    // a sphere this takes the error at 60 degrees from 0.5 % and 2.6 degrees to 0.01 % and 0.1
    // degrees (docs/wrap.md).
    void offer(const FrontVertex& p, std::uint32_t qi, glm::dvec2 step, glm::dvec3 e,
               double length) {
        FrontVertex& q = front_[qi];
        const glm::dvec2 xp = p.xy;
        const double rp = glm::length(xp);
        const double G = p.jacobi, dG = p.djacobi;
        const bool polar = rp > 1e-9 * s_.diagonal;
        if (polar) {
            const glm::dvec2 u = xp / rp, t(-u.y, u.x);
            const double st = glm::dot(step, t);
            // Past a conjugate point (G -> 0) the map is singular; a 20x stretch marks the fold.
            if (G > 0.05 * rp) {
                const double stretch = rp / G;
                step += (stretch - 1.0) * st * t +
                        st * st * (dG / (2.0 * G) - stretch * stretch / (2.0 * rp)) * u;
            } else {
                step += 19.0 * st * t;
            }
        }
        const glm::dvec2 xy = xp + step;
        if (!std::isfinite(xy.x) || !std::isfinite(xy.y)) return;
        if (q.first_length < 0.0) {
            q.first_xy = xy;
            q.first_length = length;
            q.n = oriented_normal(q.global, p.n);
        } else if (glm::length(xy - q.first_xy) > q.first_length + length) {
            // Two fixed neighbours' views of q can differ by no more than the two edges to them
            // unless they lie on different sheets of the map (the fronts meeting round the back of
            // a cylinder or behind a hole); averaging across sheets would put q nowhere.
            return;
        }
        const double rq = glm::length(xy), dr = rq - rp;
        const double k = 0.5 * static_cast<double>(s_.curvature[p.global] + s_.curvature[q.global]);
        // Bounded, so that a needle triangle's huge angle-defect curvature cannot run away.
        const double gq = std::clamp(G + dG * dr, -8.0 * rq, 8.0 * rq);
        const double dgq = std::clamp(dG - k * G * dr, -8.0, 8.0);
        if (polar) {
            // A turn of at most a few hundredths of a radian per edge: first order, as the frame
            // is renormalised when q is fixed (and sin dphi for dphi, which is large only near
            // the anchor, where G' = 1 and the turn vanishes).
            const double dphi = rq > 0.0 ? (xp.x * xy.y - xp.y * xy.x) / (rp * rq) : 0.0;
            const double turn = -(1.0 - 0.5 * (dG + dgq)) * dphi;
            e += turn * glm::cross(q.n, e);
        }
        // Coincident vertices (a zero weld tolerance) weigh as if 1e-9 of the model apart.
        const double floor = 1e-9 * s_.diagonal;
        const double w = 1.0 / std::max(length * length, floor * floor + 1e-300);
        q.w += w;
        q.xy += w * xy;
        q.jacobi += w * gq;
        q.djacobi += w * dgq;
        q.e += w * e;
        const double was = q.key;
        q.key = glm::length(q.xy / q.w);
        if (q.w == w || q.key < was) heap_.push({static_cast<float>(q.key), qi});
    }

    struct Entry {
        float key;
        std::uint32_t vertex;
        bool operator>(const Entry& o) const { return key > o.key; }
    };
    const WeldedSurface& s_;
    const Region& region_;
    double reach_;
    std::vector<std::uint32_t> local_;  // welded vertex -> region-local, or kNone
    std::vector<FrontVertex> front_;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> heap_;
    std::vector<Candidate> candidates_;
};

// Folded: the map turns the triangle over (relative to the normals the propagation settled on at
// its corners) or stretches it beyond `max_stretch`.
bool folded(const WeldedSurface& s, std::uint32_t t, const WrapMap& map,
            const std::vector<std::int8_t>& side, double max_stretch) {
    const std::uint32_t* c = &s.corner_vertex[t * 3];
    const glm::dvec3 a = dvec(s.positions[c[0]]);
    const glm::dvec3 ab = dvec(s.positions[c[1]]) - a, ac = dvec(s.positions[c[2]]) - a;
    glm::dvec3 nf = dvec(s.face_normals[t]);
    const glm::dvec3 up = static_cast<double>(side[c[0]]) * dvec(s.normals[c[0]]) +
                          static_cast<double>(side[c[1]]) * dvec(s.normals[c[1]]) +
                          static_cast<double>(side[c[2]]) * dvec(s.normals[c[2]]);
    if (glm::dot(nf, up) < 0.0) nf = -nf;
    // The triangle in its own plane, oriented by nf: E's columns are its edges there.
    const glm::dvec3 t1 = glm::normalize(ab), t2 = glm::cross(nf, t1);
    const glm::dmat2 E(glm::dot(ab, t1), glm::dot(ab, t2), glm::dot(ac, t1), glm::dot(ac, t2));
    const glm::dvec2 xa(map.vertex_xy[c[0]]);
    const glm::dmat2 M(glm::dvec2(map.vertex_xy[c[1]]) - xa, glm::dvec2(map.vertex_xy[c[2]]) - xa);
    const double det_e = glm::determinant(E);
    if (!(std::fabs(det_e) > 0.0)) return false;
    const glm::dmat2 J = M * glm::inverse(E);
    const double det = glm::determinant(J);
    if (!(det > 0.0)) return true;
    const double ss = J[0][0] * J[0][0] + J[0][1] * J[0][1] + J[1][0] * J[1][0] + J[1][1] * J[1][1];
    const double sigma_max2 = 0.5 * (ss + std::sqrt(std::max(0.0, ss * ss - 4.0 * det * det)));
    return sigma_max2 > max_stretch * max_stretch;
}

bool meets_detail(const WeldedSurface& s, std::uint32_t t, const WrapMap& map,
                  const glm::vec2& half) {
    glm::vec2 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
    for (int k = 0; k < 3; ++k) {
        lo = glm::min(lo, map.corner_xy(s, t, k));
        hi = glm::max(hi, map.corner_xy(s, t, k));
    }
    return lo.x <= half.x && hi.x >= -half.x && lo.y <= half.y && hi.y >= -half.y;
}

// Marks Mapped triangles that land on the same point of the detail as another Mapped triangle:
// the cell centres of a grid over the detail rectangle are each owned by the one triangle whose
// interior holds them. Edge functions are evaluated with the edge's vertices in welded-index
// order, so two triangles sharing an edge never both hold a point on it. The grid has about one
// cell per triangle: an overlap smaller than a cell (a sliver) may go unseen, a fold of a few
// triangles does not.
void mark_overlaps(const WeldedSurface& s, WrapMap* m, const glm::vec2& half) {
    std::vector<std::uint32_t> candidates;
    for (const std::uint32_t t : m->region) {
        if (m->faces[t] == WrapFace::Mapped && !s.degenerate(t) && meets_detail(s, t, *m, half))
            candidates.push_back(t);
    }
    if (candidates.size() < 2 || !(half.x > 0.0f) || !(half.y > 0.0f)) return;
    const double hx = static_cast<double>(half.x), hy = static_cast<double>(half.y);
    const double cell = std::sqrt(4.0 * hx * hy / static_cast<double>(candidates.size()));
    const int nx = static_cast<int>(std::clamp(std::ceil(2.0 * hx / cell), 1.0, 2048.0));
    const int ny = static_cast<int>(std::clamp(std::ceil(2.0 * hy / cell), 1.0, 2048.0));
    const double cx = 2.0 * hx / nx, cy = 2.0 * hy / ny;  // cell size
    std::vector<std::uint32_t> owner(static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny),
                                     kNone);
    std::vector<std::uint32_t> overlapping;
    for (const std::uint32_t t : candidates) {
        const std::uint32_t* c = &s.corner_vertex[t * 3];
        // Corners in cell units, cell centres at integers + 0.5.
        glm::dvec2 p[3];
        for (int k = 0; k < 3; ++k) {
            const glm::dvec2 xy(m->vertex_xy[c[k]]);
            p[k] = glm::dvec2((xy.x + hx) / cx, (xy.y + hy) / cy);
        }
        const double area =
            (p[1].x - p[0].x) * (p[2].y - p[0].y) - (p[1].y - p[0].y) * (p[2].x - p[0].x);
        if (area == 0.0) continue;
        // e_k(q) = A q.x + B q.y + C > 0 inside, from edge k's vertices in welded-index order.
        double A[3], B[3], C[3];
        for (int k = 0; k < 3; ++k) {
            const int i = k, j = (k + 1) % 3;
            const bool forward = c[i] < c[j];
            const glm::dvec2& a = forward ? p[i] : p[j];
            const glm::dvec2& b = forward ? p[j] : p[i];
            const double sign = (forward ? 1.0 : -1.0) * (area > 0.0 ? 1.0 : -1.0);
            A[k] = -(b.y - a.y) * sign;
            B[k] = (b.x - a.x) * sign;
            C[k] = ((b.y - a.y) * a.x - (b.x - a.x) * a.y) * sign;
        }
        const glm::dvec2 lo = glm::min(p[0], glm::min(p[1], p[2]));
        const glm::dvec2 hi = glm::max(p[0], glm::max(p[1], p[2]));
        const int x0 = static_cast<int>(std::clamp(std::floor(lo.x - 0.5), 0.0, nx - 1.0));
        const int y0 = static_cast<int>(std::clamp(std::floor(lo.y - 0.5), 0.0, ny - 1.0));
        const int x1 = static_cast<int>(std::clamp(std::ceil(hi.x - 0.5), 0.0, nx - 1.0));
        const int y1 = static_cast<int>(std::clamp(std::ceil(hi.y - 0.5), 0.0, ny - 1.0));
        bool overlaps = false;
        for (int y = y0; y <= y1; ++y) {
            const double qy = y + 0.5;
            for (int x = x0; x <= x1; ++x) {
                const double qx = x + 0.5;
                if (!(A[0] * qx + B[0] * qy + C[0] > 0.0) ||
                    !(A[1] * qx + B[1] * qy + C[1] > 0.0) || !(A[2] * qx + B[2] * qy + C[2] > 0.0))
                    continue;
                std::uint32_t& o = owner[static_cast<std::size_t>(y) * nx + x];
                if (o == kNone) {
                    o = t;
                } else {
                    overlaps = true;
                    overlapping.push_back(o);
                }
            }
        }
        if (overlaps) overlapping.push_back(t);
    }
    for (const std::uint32_t t : overlapping) m->faces[t] = WrapFace::Folded;
}

std::string count_sentence(std::size_t n, const char* one, const char* many) {
    return std::to_string(n) + (n == 1 ? one : many);
}

void write_warnings(WrapReport* r) {
    if (r->faces_folded > 0) {
        r->warnings.push_back(
            "the wrapped detail overlaps itself on " +
            count_sentence(r->faces_folded, " face", " faces") +
            " (the surface folds back, or the wrap meets itself round the back or behind a hole)");
    }
    if (r->faces_disconnected > 0) {
        r->warnings.push_back(
            count_sentence(r->faces_disconnected, " face inside the box is",
                           " faces inside the box are") +
            " not connected to the surface under the anchor and cannot be wrapped");
    }
}

}  // namespace

SurfaceHit cast_ray(const WeldedSurface& surface, const glm::vec3& origin,
                    const glm::vec3& direction, float max_distance) {
    SurfaceHit best;
    const glm::dvec3 o = dvec(origin), dir = dvec(direction);
    const glm::dvec3 end = o + dir * static_cast<double>(max_distance);
    const glm::dvec3 lo = glm::min(o, end), hi = glm::max(o, end);
    double best_r = std::numeric_limits<double>::infinity();
    for (std::size_t t = 0; t < surface.triangle_count; ++t) {
        const glm::dvec3 tlo = dvec(surface.face_min[t]), thi = dvec(surface.face_max[t]);
        if (tlo.x > hi.x || thi.x < lo.x || tlo.y > hi.y || thi.y < lo.y || tlo.z > hi.z ||
            thi.z < lo.z || surface.degenerate(t))
            continue;
        const std::uint32_t* c = &surface.corner_vertex[t * 3];
        const glm::dvec3 a = dvec(surface.positions[c[0]]), b = dvec(surface.positions[c[1]]),
                         cc = dvec(surface.positions[c[2]]);
        glm::dvec3 bary;
        const double r = intersect(o, dir, a, b, cc, &bary);
        if (r < 0.0 || r > static_cast<double>(max_distance) || r >= best_r) continue;
        best_r = r;
        best.hit = true;
        best.triangle = static_cast<std::uint32_t>(t);
        best.barycentric = glm::vec3(bary);
        best.point = glm::vec3(bary.x * a + bary.y * b + bary.z * cc);
        best.distance = static_cast<float>(r);
    }
    return best;
}

SurfaceHit cast_anchor_ray(const WeldedSurface& surface, const BoxFrame& box) {
    const glm::mat3 world_from_box = glm::transpose(box.box_from_world_rotation);
    const glm::vec3 z = world_from_box[2];
    return cast_ray(surface, box.center + z * box.half.z, -z, box.size.z);
}

WrapFrame make_wrap_frame(const WeldedSurface& surface, const SurfaceHit& hit,
                          const BoxFrame& box) {
    WrapFrame f;
    f.origin = hit.point;
    const glm::dvec3 face = dvec(surface.face_normals[hit.triangle]);
    glm::dvec3 z(0.0);
    for (int k = 0; k < 3; ++k) {
        glm::dvec3 n = dvec(surface.normals[surface.corner_vertex[hit.triangle * 3 + k]]);
        if (glm::dot(n, face) < 0.0) n = -n;
        z += static_cast<double>(hit.barycentric[k]) * n;
    }
    const double len = glm::length(z);
    z = len > 1e-6 ? z / len : face;
    const glm::mat3 world_from_box = glm::transpose(box.box_from_world_rotation);
    const glm::dvec3 box_x = dvec(world_from_box[0]), box_y = dvec(world_from_box[1]),
                     box_z = dvec(world_from_box[2]);
    if (glm::dot(z, box_z) < 0.0) {
        z = -z;
        f.normal_turned = true;
    }
    glm::dvec3 x = box_x - glm::dot(box_x, z) * z, y;
    if (glm::length(x) >= 1e-3) {
        x = glm::normalize(x);
        y = glm::cross(z, x);
    } else {
        f.x_from_box_y = true;
        y = box_y - glm::dot(box_y, z) * z;
        y = glm::length(y) > 1e-6 ? glm::normalize(y) : perpendicular(z);
        x = glm::cross(y, z);
    }
    f.x = glm::vec3(x);
    f.y = glm::vec3(y);
    f.z = glm::vec3(z);
    return f;
}

void compute_wrap_map(WrapMap* out, const WeldedSurface& surface, const BoxFrame& box,
                      const WrapOptions& options) {
    WrapMap& m = *out;
    m.vertex_xy.assign(surface.vertex_count(), glm::vec2(0.0f));
    m.vertex_reached.assign(surface.vertex_count(), 0);
    m.faces.assign(surface.triangle_count, WrapFace::Outside);
    m.region.clear();
    m.report = WrapReport{};
    m.frame = WrapFrame{};

    const std::vector<std::uint8_t> meets = faces_meeting_box(surface, box);
    m.anchor = cast_anchor_ray(surface, box);
    Region region;
    if (m.anchor.hit) {
        region = connected_region(surface, meets, m.anchor.triangle);
    } else {
        region.in.assign(surface.triangle_count, 0);
        m.report.error =
            "the ray from the centre of the box's front face meets no surface inside the box: "
            "there is nothing to wrap round";
    }
    for (std::size_t t = 0; t < surface.triangle_count; ++t) {
        if (meets[t] || region.in[t]) ++m.report.faces_in_box;
        if (meets[t] && !region.in[t]) {
            m.faces[t] = WrapFace::Disconnected;
            ++m.report.faces_disconnected;
        }
    }
    if (m.anchor.hit) {
        m.frame = make_wrap_frame(surface, m.anchor, box);
        const double reach = options.reach > 0.0f
                                 ? static_cast<double>(options.reach)
                                 : static_cast<double>(glm::length(glm::vec2(box.half)));
        Propagation propagation(surface, region, reach + region.longest_edge);
        propagation.seed(m.frame, m.anchor.triangle);
        propagation.run();
        std::vector<std::int8_t> side(surface.vertex_count(), 1);
        m.report.vertices_reached = propagation.write(&m, &side);

        const glm::vec2 half(box.half);
        for (const std::uint32_t t : region.faces) {
            const std::uint32_t* c = &surface.corner_vertex[t * 3];
            if (!m.vertex_reached[c[0]] || !m.vertex_reached[c[1]] || !m.vertex_reached[c[2]]) {
                m.faces[t] = WrapFace::BeyondReach;
                ++m.report.faces_beyond_reach;
                continue;
            }
            m.region.push_back(t);
            ++m.report.faces_mapped;
            if (surface.degenerate(t)) {
                m.faces[t] = WrapFace::Mapped;
                ++m.report.faces_degenerate;
            } else if (folded(surface, t, m, side, static_cast<double>(options.fold_stretch))) {
                m.faces[t] = WrapFace::Folded;
            } else {
                m.faces[t] = WrapFace::Mapped;
            }
        }
        mark_overlaps(surface, &m, half);
        m.report.faces_folded = 0;
        for (const std::uint32_t t : m.region) {
            if (m.faces[t] == WrapFace::Folded && meets_detail(surface, t, m, half))
                ++m.report.faces_folded;
        }
    }
    write_warnings(&m.report);
}

}  // namespace texstitch::internal
