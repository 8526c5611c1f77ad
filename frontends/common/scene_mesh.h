/* scene_mesh.h - the scene's geometry (see scene_mesh.c). */
#ifndef COASTER_SCENE_MESH_H
#define COASTER_SCENE_MESH_H
#include "scene.h"

void mesh_teapot(const teapot *pot);
void mesh_track(const coaster_track *tr);
void mesh_curve(const coaster_track *tr);
void mesh_controls(const scene *sc, const coaster_track *tr);
void mesh_ground(void);
#endif
