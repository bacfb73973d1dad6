/* A small freeglut program of gfxsim's own, made to be recorded with apitrace
 * (scripts/record_traces.sh): it loads an OBJ mesh (by default glmark2's
 * Stanford bunny), computes smooth vertex normals, and draws it lit with one
 * glDrawElements from client arrays per frame, turning by a fixed step per
 * frame (not by the clock, so every recording draws the same frames). It
 * exits after N frames.
 *
 *   record_bunny [-frames N] [-size WxH] [-grid G] [mesh.obj]
 *
 * -grid G simplifies the mesh by vertex clustering on a GxGxG grid (every
 * vertex moves to the mean of its cell, triangles that collapse are
 * dropped): apitrace stores the client arrays again at every draw, and the
 * full 69,666-triangle bunny makes 1.2 MB per frame. 0 keeps the full mesh.
 *
 * The OBJ reader takes "v x y z" and "f a b c ..." lines (polygons as fans,
 * "a/t/n" forms by their first index, negative indices from the end) and
 * ignores the rest: enough for the glmark2 models. */
#include <GL/freeglut.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static float *positions, *normals;
static GLushort *indices;
static size_t vertex_count, index_count, vertex_cap, index_cap;
static int frames_left = 4, frame_no;

static void die(const char *what) {
  fprintf(stderr, "record_bunny: %s\n", what);
  exit(1);
}

static void *grow(void *p, size_t *cap, size_t need, size_t elem) {
  if (need <= *cap) return p;
  *cap = need * 2;
  p = realloc(p, *cap * elem);
  if (!p) die("out of memory");
  return p;
}

static long resolve_index(long i) { return i < 0 ? (long)vertex_count + i : i - 1; }

static void load_obj(const char *path) {
  FILE *f = fopen(path, "r");
  char line[1024];
  if (!f) die("cannot open the mesh");
  while (fgets(line, sizeof line, f)) {
    if (line[0] == 'v' && line[1] == ' ') {
      positions = grow(positions, &vertex_cap, vertex_count + 1, 3 * sizeof(float));
      float *p = positions + 3 * vertex_count;
      if (sscanf(line + 2, "%f %f %f", &p[0], &p[1], &p[2]) != 3) die("bad v line");
      ++vertex_count;
    } else if (line[0] == 'f' && line[1] == ' ') {
      long corner[64];
      int n = 0;
      for (char *tok = strtok(line + 2, " \t\r\n"); tok && n < 64; tok = strtok(NULL, " \t\r\n"))
        corner[n++] = resolve_index(strtol(tok, NULL, 10));
      for (int k = 1; k + 1 < n; ++k) {
        long tri[3] = {corner[0], corner[k], corner[k + 1]};
        indices = grow(indices, &index_cap, index_count + 3, sizeof(GLushort));
        for (int j = 0; j < 3; ++j) {
          if (tri[j] < 0 || tri[j] >= (long)vertex_count || tri[j] > 65535) die("face index out of range");
          indices[index_count++] = (GLushort)tri[j];
        }
      }
    }
  }
  fclose(f);
  if (!vertex_count || !index_count) die("empty mesh");
}

/* Centres the mesh on the origin and scales it into the unit sphere. */
static void normalise_positions(void) {
  float lo[3] = {1e30f, 1e30f, 1e30f}, hi[3] = {-1e30f, -1e30f, -1e30f}, c[3], r = 0;
  for (size_t v = 0; v < vertex_count; ++v)
    for (int a = 0; a < 3; ++a) {
      lo[a] = fminf(lo[a], positions[3 * v + a]);
      hi[a] = fmaxf(hi[a], positions[3 * v + a]);
    }
  for (int a = 0; a < 3; ++a) c[a] = 0.5f * (lo[a] + hi[a]);
  for (size_t v = 0; v < vertex_count; ++v) {
    float d2 = 0;
    for (int a = 0; a < 3; ++a) {
      positions[3 * v + a] -= c[a];
      d2 += positions[3 * v + a] * positions[3 * v + a];
    }
    r = fmaxf(r, sqrtf(d2));
  }
  for (size_t k = 0; k < 3 * vertex_count; ++k) positions[k] /= r;
}

/* Vertex clustering (see the note at the top): cells of a G^3 grid over the
 * unit cube around the normalised mesh. */
static void simplify(int grid) {
  const size_t cells = (size_t)grid * grid * grid;
  long *cell_vertex = malloc(cells * sizeof(long));
  long *remap = malloc(vertex_count * sizeof(long));
  float *sum = calloc(3 * vertex_count, sizeof(float));
  int *members = calloc(vertex_count, sizeof(int));
  size_t kept = 0, out = 0;
  if (!cell_vertex || !remap || !sum || !members) die("out of memory");
  for (size_t c = 0; c < cells; ++c) cell_vertex[c] = -1;
  for (size_t v = 0; v < vertex_count; ++v) {
    size_t cell = 0;
    for (int a = 0; a < 3; ++a) {
      int i = (int)((positions[3 * v + a] + 1.0f) * 0.5f * grid);
      i = i < 0 ? 0 : i >= grid ? grid - 1 : i;
      cell = cell * grid + (size_t)i;
    }
    if (cell_vertex[cell] < 0) cell_vertex[cell] = (long)kept++;
    remap[v] = cell_vertex[cell];
    for (int a = 0; a < 3; ++a) sum[3 * remap[v] + a] += positions[3 * v + a];
    ++members[remap[v]];
  }
  for (size_t v = 0; v < kept; ++v)
    for (int a = 0; a < 3; ++a) positions[3 * v + a] = sum[3 * v + a] / members[v];
  for (size_t t = 0; t < index_count; t += 3) {
    const long a = remap[indices[t]], b = remap[indices[t + 1]], c = remap[indices[t + 2]];
    if (a == b || b == c || a == c) continue;
    indices[out++] = (GLushort)a;
    indices[out++] = (GLushort)b;
    indices[out++] = (GLushort)c;
  }
  vertex_count = kept;
  index_count = out;
  free(cell_vertex);
  free(remap);
  free(sum);
  free(members);
  if (!index_count) die("the grid is too coarse: no triangle is left");
}

/* Smooth normals: the area-weighted face normals around each vertex. */
static void compute_normals(void) {
  normals = calloc(3 * vertex_count, sizeof(float));
  if (!normals) die("out of memory");
  for (size_t t = 0; t < index_count; t += 3) {
    const float *a = positions + 3 * indices[t], *b = positions + 3 * indices[t + 1],
                *c = positions + 3 * indices[t + 2];
    const float u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
    const float w[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    const float n[3] = {u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]};
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) normals[3 * indices[t + j] + k] += n[k];
  }
  for (size_t v = 0; v < vertex_count; ++v) {
    float *n = normals + 3 * v;
    const float len = sqrtf(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    if (len > 0)
      for (int k = 0; k < 3; ++k) n[k] /= len;
  }
}

static void reshape(int w, int h) {
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  const double aspect = h > 0 ? (double)w / h : 1.0;
  glFrustum(-0.5 * aspect, 0.5 * aspect, -0.5, 0.5, 1.0, 10.0);
  glMatrixMode(GL_MODELVIEW);
}

static void display(void) {
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glLoadIdentity();
  glTranslatef(0.0f, 0.0f, -3.0f);
  glRotatef(20.0f, 1.0f, 0.0f, 0.0f);
  glRotatef(30.0f * (float)frame_no, 0.0f, 1.0f, 0.0f);
  glDrawElements(GL_TRIANGLES, (GLsizei)index_count, GL_UNSIGNED_SHORT, indices);
  glutSwapBuffers();
  ++frame_no;
  if (--frames_left <= 0) glutLeaveMainLoop();
  else glutPostRedisplay();
}

static void init_gl(void) {
  static const GLfloat light_dir[4] = {0.3f, 0.6f, 1.0f, 0.0f};
  static const GLfloat light_diffuse[4] = {1.0f, 1.0f, 0.95f, 1.0f};
  static const GLfloat ambient[4] = {0.15f, 0.15f, 0.2f, 1.0f};
  static const GLfloat material[4] = {0.75f, 0.6f, 0.45f, 1.0f};
  glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glLightfv(GL_LIGHT0, GL_POSITION, light_dir);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, light_diffuse);
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
  glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, material);
  glShadeModel(GL_SMOOTH);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_NORMAL_ARRAY);
  glVertexPointer(3, GL_FLOAT, 0, positions);
  glNormalPointer(GL_FLOAT, 0, normals);
}

int main(int argc, char **argv) {
  const char *mesh = "/usr/share/glmark2/models/bunny.obj";
  int width = 320, height = 240, grid = 0;
  glutInit(&argc, argv);
  for (int i = 1; i < argc; ++i) {
    if (!strcmp(argv[i], "-frames") && i + 1 < argc) frames_left = atoi(argv[++i]);
    else if (!strcmp(argv[i], "-size") && i + 1 < argc) {
      if (sscanf(argv[++i], "%dx%d", &width, &height) != 2) die("-size wants WxH");
    } else if (!strcmp(argv[i], "-grid") && i + 1 < argc) grid = atoi(argv[++i]);
    else mesh = argv[i];
  }
  if (frames_left < 1 || width < 1 || height < 1 || grid < 0 || grid > 1024) die("bad arguments");
  load_obj(mesh);
  normalise_positions();
  if (grid > 0) simplify(grid);
  compute_normals();
  glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH);
  glutInitWindowSize(width, height);
  glutCreateWindow("gfxsim bunny");
  glutSetOption(GLUT_ACTION_ON_WINDOW_CLOSE, GLUT_ACTION_GLUTMAINLOOP_RETURNS);
  init_gl();
  glutReshapeFunc(reshape);
  glutDisplayFunc(display);
  glutMainLoop();
  return 0;
}
