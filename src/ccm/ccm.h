/* ccm/ccm.h — the C API of ccm (C99; usable from C++, and through the C ABI from Python's ctypes
 * or cffi, Rust, Go, Julia, ...). See docs/c-api.md for a tour and the Python example.
 *
 * Conventions
 * - Objects are opaque handles made by a ccm_*_new / ccm_*_create / ccm_*_load call and released
 *   by the matching ccm_*_free (which accepts NULL). Nothing is shared between handles.
 * - Every call that can fail returns a ccm_status (CCM_OK = 0) and writes its outputs only on
 *   success. No C++ exception, type or allocation crosses this interface.
 * - Messages: a ccm_context holds the message of the last failing call made with it ("camera.png:
 *   truncated PNG data"); ccm_context_message returns it (an empty string after a successful call).
 *   Pass NULL as context when you only want the code. A context is used by one thread at a time;
 *   use one per thread (handles made with one context may be used with another). There is no
 *   global state: concurrent calls with different contexts and handles are safe.
 * - Pointers returned by getters (arrays, strings) belong to the handle and stay valid until it
 *   is freed (or, for ccm_context_message, until the next call with that context).
 * - Coordinates are image pixels, origin at the top-left corner of pixel (0, 0), y down; pixel
 *   (x, y) is the square [x, x+1] x [y, y+1]. LSD's segments use LSD 1.6's own frame (origin at
 *   the centre of pixel (0, 0)): add 0.5 to reach the pixel-corner frame.
 *
 * SPDX-License-Identifier: MIT
 */
#ifndef CCM_C_API_H
#define CCM_C_API_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* ------------------------------------------------------------------------------------------ */
/* Status, context, version                                                                     */
/* ------------------------------------------------------------------------------------------ */

typedef enum ccm_status {
    CCM_OK = 0,
    CCM_INVALID_ARGUMENT = 1, /* a NULL pointer, a bad size, an option out of range, ...      */
    CCM_LIMIT_EXCEEDED = 2,   /* the input is larger than the limits in ccm_options allow      */
    CCM_BUDGET_EXHAUSTED = 3, /* a bounded loop stopped early (the output is valid, weaker)    */
    CCM_DECODE_ERROR = 4,     /* bytes that are not a readable image or file format            */
    CCM_IO_ERROR = 5,         /* a file could not be opened, read or written                   */
    CCM_INTERNAL_ERROR = 6,   /* a validator found a broken guarantee: a bug, please report it */
    CCM_OUT_OF_MEMORY = 7     /* an allocation failed (only in builds with C++ exceptions)    */
} ccm_status;

/* Name of a status ("invalid_argument"); "unknown" for a value not listed above. Never NULL.
 * (The parameter is an int so that any value a caller passes is well-defined.) */
const char* ccm_status_name(int status);

/* Version of the library ("0.1.0"), and CCM_C_API_VERSION it was built with. */
const char* ccm_version(void);
int ccm_c_api_version(void);
#define CCM_C_API_VERSION 1

typedef struct ccm_context ccm_context;

/* A new context, or NULL when out of memory. */
ccm_context* ccm_context_new(void);
void ccm_context_free(ccm_context* context);
/* The message of the last failing call made with `context`; "" after a success. Never NULL
 * (also for a NULL context). */
const char* ccm_context_message(const ccm_context* context);

/* ------------------------------------------------------------------------------------------ */
/* Images                                                                                       */
/* ------------------------------------------------------------------------------------------ */

typedef enum ccm_sample_type {
    CCM_U8 = 0,  /* 0..255 */
    CCM_U16 = 1, /* 0..65535, native byte order */
    CCM_F32 = 2  /* any finite value, read on the 0..255 scale */
} ccm_sample_type;

typedef struct ccm_image ccm_image;

/* Decodes an image file (PNG, JPEG, PGM/PPM, BMP, TGA, GIF, PSD, HDR). 16-bit PNG/PGM/PSD stay
 * 16-bit, HDR becomes f32, the rest 8-bit; channels as stored (1 gray, 2 gray+alpha, 3 RGB,
 * 4 RGBA). Errors: CCM_INVALID_ARGUMENT (NULL path or out), CCM_IO_ERROR, CCM_DECODE_ERROR,
 * CCM_LIMIT_EXCEEDED (larger than the default limits). */
ccm_status ccm_image_load(ccm_context* context, const char* path, ccm_image** out);

/* Copies a caller's pixels: `height` rows of `width` pixels of `channels` (1..4) interleaved
 * samples of `type`, rows `stride_bytes` apart (>= width * channels * sample size; rows may be
 * padded). `sample_type` is a ccm_sample_type (an int, so that any value is well-defined and an
 * unknown one is refused). Errors: CCM_INVALID_ARGUMENT (NULL pointer, width/height <= 0, channels outside 1..4,
 * stride too small, unknown type), CCM_LIMIT_EXCEEDED (larger than the default limits). */
ccm_status ccm_image_create(ccm_context* context, const void* pixels, int32_t width, int32_t height,
                            int32_t channels, ptrdiff_t stride_bytes, int32_t sample_type,
                            ccm_image** out);

void ccm_image_free(ccm_image* image);

/* Size, channels and sample type. Any output pointer may be NULL. */
ccm_status ccm_image_info(ccm_context* context, const ccm_image* image, int32_t* width,
                          int32_t* height, int32_t* channels, ccm_sample_type* type);

/* Writes the image as PNG, PGM or PPM, chosen by the extension of `path` (.png, .pgm, .ppm,
 * .pnm). Errors: CCM_INVALID_ARGUMENT (NULL, another extension), CCM_IO_ERROR. */
ccm_status ccm_image_write(ccm_context* context, const ccm_image* image, const char* path);

/* ------------------------------------------------------------------------------------------ */
/* Options                                                                                      */
/* ------------------------------------------------------------------------------------------ */

/* Options of the pipeline (ccm_run) and of LSD alone (ccm_lsd uses the lsd_* fields and the
 * limits). Always fill it with ccm_options_init first, then change what you need: new fields are
 * only ever added at the end, and `struct_size` tells the library which fields your program
 * knows (the others keep their defaults). */
typedef struct ccm_options {
    size_t struct_size; /* set by ccm_options_init; do not change */

    /* LSD (Grompone von Gioi et al., IPOL 2012; LSD 1.6's parameters and defaults) */
    double lsd_scale;               /* 0.8   image scale before detection                  */
    double lsd_sigma_scale;         /* 0.6   Gaussian sigma = sigma_scale / scale          */
    double lsd_quant;               /* 2.0   bound to the gradient quantisation error      */
    double lsd_angle_tolerance_deg; /* 22.5  gradient angle tolerance                      */
    double lsd_log_eps;             /* 0.0   detection threshold on -log10(NFA)            */
    double lsd_density_threshold;   /* 0.7   minimal density of region points             */
    int32_t lsd_n_bins;             /* 1024  bins of the gradient pseudo-ordering          */

    /* Graph G (Algorithm 3 of the CCM paper) */
    double min_distance_px;     /* 3.0   epsilon: every LSD point lies within it of G; also the
                                   largest vertex move of the merge's perturbation pass       */
    double min_graph_angle_deg; /* 30.0  phi: no two edges of G meet at a smaller angle        */
    double cut_fraction;        /* 0.65  r = cut_fraction * epsilon, in (0, 1)                 */

    /* Triangulation, refinement and merge (Algorithm 4) */
    double min_angle_deg;        /* 20.0  no angle below it (refinement and merge), 0..60       */
    double max_area_px2;         /* 0 = no bound on triangle area (Triangle's -a)               */
    uint64_t max_steiner_points; /* 0 = automatic budget                                        */
    uint64_t target_faces;       /* 0 = merge as far as possible; else stop at this many faces  */
    int32_t perturb;             /* 1     run the perturbation pass (0 = off)                   */

    /* Colours and checks */
    int32_t fit_colors; /* 1  least-squares colours and nRMS (0 = stop after the merge)        */
    int32_t validate;   /* 1 in debug builds, 0 in release: check every guarantee of the result */

    /* Bounds on the input (time and memory stay predictable on untrusted input) */
    int64_t max_pixels;    /* 2^28  width * height */
    int32_t max_dimension; /* 2^17  width and height each */
    int64_t max_segments;  /* 2^21 */

    /* Added later: a program built with an older ccm.h (a smaller struct_size) keeps the default */
    int32_t threads; /* 1  threads of the data-parallel steps, >= 1; same result for any count */
} ccm_options;

/* Fills `options` with the defaults. Pass sizeof(ccm_options) as `struct_size` (the size your
 * program was compiled with). Errors: CCM_INVALID_ARGUMENT (NULL, or a struct_size the library
 * does not know: a ccm.h newer than the library). */
ccm_status ccm_options_init(ccm_options* options, size_t struct_size);

/* ------------------------------------------------------------------------------------------ */
/* The whole pipeline                                                                           */
/* ------------------------------------------------------------------------------------------ */

typedef struct ccm_result ccm_result;

/* Runs the CCM pipeline: LSD -> graph G -> constrained Delaunay triangulation and refinement ->
 * convex merge -> exact pixel coverage -> least-squares colours and nRMS. `options` may be NULL
 * (defaults). Deterministic apart from the times. Errors: CCM_INVALID_ARGUMENT (NULL image or
 * out, options out of range, or not made by ccm_options_init), CCM_LIMIT_EXCEEDED,
 * CCM_INTERNAL_ERROR (validation found a broken guarantee); the message names the stage. */
ccm_status ccm_run(ccm_context* context, const ccm_image* image, const ccm_options* options,
                   ccm_result** out);

void ccm_result_free(ccm_result* result);

/* The convex mesh. Vertices as x, y pairs (2 * vertex_count doubles). Face f has the vertices
 * face_vertices[face_offsets[f]] .. face_vertices[face_offsets[f + 1] - 1], positively oriented
 * (counter-clockwise with y up; clockwise on screen), strictly convex; face_offsets has
 * face_count + 1 entries. constrained_edges lists vertex pairs (2 * constrained_edge_count)
 * of edges on image structure (graph G). This struct will never grow. */
typedef struct ccm_mesh {
    const double* vertices;
    size_t vertex_count;
    const uint32_t* face_offsets;
    const uint32_t* face_vertices;
    size_t face_count;
    const uint32_t* constrained_edges;
    size_t constrained_edge_count;
} ccm_mesh;

ccm_status ccm_result_mesh(ccm_context* context, const ccm_result* result, ccm_mesh* out);

/* The fitted colours: face_count * channels values, colors[f * channels + c], 0..255 scale,
 * unclamped; channels is 1 (gray input) or 3 (colour input). CCM_INVALID_ARGUMENT when the run
 * had fit_colors = 0. */
ccm_status ccm_result_colors(ccm_context* context, const ccm_result* result, const double** colors,
                             size_t* count, int32_t* channels);

/* Counts, quality and per-stage wall-clock times (milliseconds) of a run. New fields are added at
 * the end only: pass sizeof(ccm_stats); the library writes the fields it has and zeroes none of
 * yours beyond them. */
typedef struct ccm_stats {
    int32_t width, height, channels; /* of the input image */
    uint64_t segments;               /* LSD segments */
    uint64_t graph_vertices, graph_edges;
    uint64_t triangles;       /* after refinement */
    uint64_t steiner_points;  /* added by the refinement */
    uint64_t faces, vertices; /* of the convex mesh */
    double min_angle_deg;     /* smallest angle over all faces */
    double nrms;              /* nRMS %, gray image; 0 without fit_colors */
    double nrms_rgb;          /* nRMS %, RGB; -1 for gray input */
    int32_t refine_budget_exhausted;
    double time_lsd_ms, time_graph_ms, time_triangulate_ms, time_refine_ms, time_merge_ms,
        time_colors_ms, time_total_ms;
} ccm_stats;

ccm_status ccm_result_stats(ccm_context* context, const ccm_result* result, ccm_stats* out,
                            size_t struct_size);

/* Size of a rendering at `scale` (round(width * scale) x round(height * scale), scale in
 * [1/64, 64]). */
ccm_status ccm_result_render_size(ccm_context* context, const ccm_result* result, double scale,
                                  int32_t* out_width, int32_t* out_height);

/* Renders the coloured mesh into a caller's 8-bit buffer of out_width x out_height pixels with
 * the result's channels (1 or 3), rows stride_bytes apart, buffer_size bytes in all (at least
 * stride_bytes * (out_height - 1) + out_width * channels). Exact box-filter anti-aliasing, any
 * size (the mesh is scaled to it). Errors: CCM_INVALID_ARGUMENT (NULL, sizes, no colours). */
ccm_status ccm_result_render(ccm_context* context, const ccm_result* result, int32_t out_width,
                             int32_t out_height, uint8_t* pixels, ptrdiff_t stride_bytes,
                             size_t buffer_size);

/* Files, as `ccm run` writes them: the mesh as OFF (exact coordinates), the coloured mesh as
 * SVG, the rendering at `scale` (1 = the input's size) as PNG. */
ccm_status ccm_result_write_off(ccm_context* context, const ccm_result* result, const char* path);
ccm_status ccm_result_write_svg(ccm_context* context, const ccm_result* result, const char* path);
ccm_status ccm_result_write_png(ccm_context* context, const ccm_result* result, const char* path,
                                double scale);

/* ------------------------------------------------------------------------------------------ */
/* Stages alone                                                                                 */
/* ------------------------------------------------------------------------------------------ */

typedef struct ccm_segments ccm_segments;

/* LSD on `image` with the lsd_* options and limits of `options` (NULL: defaults). Segments come
 * in LSD 1.6's order and format: 7 doubles each, x1 y1 x2 y2 width p -log10(NFA), in LSD 1.6's
 * frame. Scratch memory is kept in the context between calls (when context is not NULL). */
ccm_status ccm_lsd(ccm_context* context, const ccm_image* image, const ccm_options* options,
                   ccm_segments** out);
/* rows: 7 * count doubles. */
ccm_status ccm_segments_data(ccm_context* context, const ccm_segments* segments,
                             const double** rows, size_t* count);
void ccm_segments_free(ccm_segments* segments);

/* Options of the triangulator (Triangle-style switches): fill with ccm_tri_options_init. */
typedef struct ccm_tri_options {
    size_t struct_size;          /* set by ccm_tri_options_init; do not change */
    int32_t convex_hull;         /* 1: mesh the convex hull (-c); 0: the region enclosed by segments */
    int32_t use_holes;           /* 1: remove the regions of the hole points */
    int32_t quality;             /* 1: Delaunay refinement (-q); 0: the CDT only */
    double min_angle_deg;        /* 20.0 with quality, in [0, 60] */
    double max_area_px2;         /* 0 = none (-a) */
    uint64_t max_steiner_points; /* 0 = automatic */
} ccm_tri_options;

ccm_status ccm_tri_options_init(ccm_tri_options* options, size_t struct_size);

typedef struct ccm_triangulation ccm_triangulation;

/* Constrained Delaunay triangulation of a planar straight-line graph: `vertex_count` x, y pairs,
 * `segment_count` vertex index pairs, `hole_count` x, y hole points (segments and holes may be
 * NULL when their count is 0). Duplicates, crossings and overlaps are resolved. `options` may be
 * NULL (convex hull, holes, quality 20 degrees). Errors: CCM_INVALID_ARGUMENT (NULL with a
 * non-zero count, an index out of range, NaN, fewer than 3 distinct or only collinear
 * vertices, everything removed), CCM_LIMIT_EXCEEDED. A refinement stopped by its Steiner budget
 * is a success (ccm_triangulation_mesh says so). */
ccm_status ccm_triangulate(ccm_context* context, const double* vertices, size_t vertex_count,
                           const uint32_t* segments, size_t segment_count, const double* holes,
                           size_t hole_count, const ccm_tri_options* options,
                           ccm_triangulation** out);

/* The triangles: vertices as x, y pairs (input vertices first, then crossings, then Steiner
 * points); triangles as 3 vertex indices each, counter-clockwise with y up; neighbours[3t + i]
 * the triangle across the edge opposite vertex i (0xFFFFFFFF on the boundary); constrained[3t + i]
 * 1 when that edge lies on an input segment or the boundary. This struct will never grow. */
typedef struct ccm_tri_mesh {
    const double* vertices;
    size_t vertex_count;
    const uint32_t* triangles;
    const uint32_t* neighbours;
    const uint8_t* constrained;
    size_t triangle_count;
    uint64_t crossing_vertices; /* made where input segments cross */
    uint64_t steiner_points;    /* added by the refinement */
    double min_angle_deg;       /* smallest angle of the mesh */
    int32_t budget_exhausted;   /* the refinement stopped at its Steiner budget */
} ccm_tri_mesh;

ccm_status ccm_triangulation_mesh(ccm_context* context, const ccm_triangulation* triangulation,
                                  ccm_tri_mesh* out);
void ccm_triangulation_free(ccm_triangulation* triangulation);

#ifdef __cplusplus
} /* extern "C" */
#endif

#endif /* CCM_C_API_H */
