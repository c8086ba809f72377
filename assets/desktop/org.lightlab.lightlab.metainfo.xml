<?xml version="1.0" encoding="UTF-8"?>
<component type="desktop-application">
  <id>org.lightlab.lightlab</id>
  <metadata_license>CC0-1.0</metadata_license>
  <project_license>MIT OR Apache-2.0</project_license>
  <name>lightlab</name>
  <summary>Explore the classic illumination model</summary>
  <description>
    <p>
      lightlab teaches the classic illumination model: ambient light, Lambert diffuse
      reflection, Phong specular highlights, distance attenuation and spotlights, in the
      textbook form and in the OpenGL 1.x variant.
    </p>
    <p>
      The explorer shows a lit object, every term of the model at the pixel under the
      pointer, and the matching OpenGL 1.x code. Lessons walk a class through the model step
      by step, and exercises are graded against a double-precision reference renderer.
      The same scenes render headless to PNG images for handouts and snapshot tests.
    </p>
  </description>
  <launchable type="desktop-id">lightlab.desktop</launchable>
  <categories>
    <category>Education</category>
    <category>Science</category>
    <category>Graphics</category>
  </categories>
  <provides>
    <binary>lightlab</binary>
  </provides>
  <content_rating type="oars-1.1" />
  <releases>
    <release version="0.1.0" date="2026-12-21" />
  </releases>
</component>
