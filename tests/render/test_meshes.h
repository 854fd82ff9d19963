// Small mesh and image files the render tests write: a two-material Collada square, a square without any
// material, and a two-colour texture.
#pragma once

#include <string>

#include "image/png.h"
#include "render/image.h"

// a 2 m x 2 m square in the z = 0 plane: its left half red, its right half blue, as two Collada materials
inline const char* kTwoMaterialDae = R"DAE(<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><unit name="meter" meter="1"/><up_axis>Z_UP</up_axis></asset>
  <library_effects>
    <effect id="red-fx"><profile_COMMON><technique sid="common"><lambert><diffuse><color>0.9 0.1 0.1 1</color></diffuse></lambert></technique></profile_COMMON></effect>
    <effect id="blue-fx"><profile_COMMON><technique sid="common"><lambert><diffuse><color>0.1 0.1 0.9 1</color></diffuse></lambert></technique></profile_COMMON></effect>
  </library_effects>
  <library_materials>
    <material id="red" name="red"><instance_effect url="#red-fx"/></material>
    <material id="blue" name="blue"><instance_effect url="#blue-fx"/></material>
  </library_materials>
  <library_geometries>
    <geometry id="quad" name="quad"><mesh>
      <source id="pos"><float_array id="pos-a" count="18">-1 -1 0 0 -1 0 0 1 0 -1 1 0 1 -1 0 1 1 0</float_array>
        <technique_common><accessor source="#pos-a" count="6" stride="3"><param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/></accessor></technique_common></source>
      <vertices id="verts"><input semantic="POSITION" source="#pos"/></vertices>
      <triangles material="m_red" count="2"><input semantic="VERTEX" source="#verts" offset="0"/><p>0 1 2 0 2 3</p></triangles>
      <triangles material="m_blue" count="2"><input semantic="VERTEX" source="#verts" offset="0"/><p>1 4 5 1 5 2</p></triangles>
    </mesh></geometry>
  </library_geometries>
  <library_visual_scenes>
    <visual_scene id="scene"><node id="n"><instance_geometry url="#quad"><bind_material><technique_common>
      <instance_material symbol="m_red" target="#red"/><instance_material symbol="m_blue" target="#blue"/>
    </technique_common></bind_material></instance_geometry></node></visual_scene>
  </library_visual_scenes>
  <scene><instance_visual_scene url="#scene"/></scene>
</COLLADA>
)DAE";

// a 2 m x 2 m square in the z = 0 plane, normal +z, with texture coordinates ((0, 0) at x = y = -1) and no
// material (no .mtl): the OBJ of a part without colours of its own
inline const char* kPlainQuadObj = "v -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n"
                                   "vn 0 0 1\nf 1/1/1 2/2/1 3/3/1\nf 1/1/1 3/3/1 4/4/1\n";

// a 2 x 1 image: red on the left, blue on the right
inline std::string redBluePng() {
  render::RgbImage img;
  img.resize(2, 1);
  img.pixels = {230, 20, 20, 20, 20, 230};
  return image::encodePng(img);
}
