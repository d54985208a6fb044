# End-to-end tests: the solidray program on real scene files.
set(SOLIDRAY_BIN $<TARGET_FILE:solidray>)
set(IMGDIFF_BIN $<TARGET_FILE:solidray-imgdiff>)
set(TEST_OUT ${CMAKE_CURRENT_BINARY_DIR}/out)

# image_test(NAME WIDTH HEIGHT MIN_PSNR MAX_VISIBLE_SHARE [REFERENCE]): renders tests/scenes/NAME.pov and
# compares it with tests/reference/NAME.png (rendered by POV-Ray 3.7, see tools/bless-references),
# or with tests/reference/REFERENCE.png: POV-Ray's render of another scene that draws the same.
function(image_test name width height min_psnr max_visible_share)
  set(reference ${name})
  if(ARGC GREATER 5)
    set(reference ${ARGV5})
  endif()
  add_test(NAME image.${name}
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/image_test.sh ${SOLIDRAY_BIN} ${IMGDIFF_BIN}
            ${CMAKE_CURRENT_SOURCE_DIR}/scenes/${name}.pov ${CMAKE_CURRENT_SOURCE_DIR}/reference/${reference}.png
            ${TEST_OUT} ${width} ${height} ${min_psnr} ${max_visible_share})
endfunction()

# alpha_image_test(NAME WIDTH HEIGHT MIN_PSNR MAX_VISIBLE_SHARE MIN_ALPHA_PSNR): image_test for
# a scene rendered with +UA (on its reference line): the colours as image_test compares them
# (straight alpha: clear pixels are 0 in both), and the alpha channels at MIN_ALPHA_PSNR dB.
function(alpha_image_test name width height min_psnr max_visible_share min_alpha_psnr)
  add_test(NAME image.${name}
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/image_test.sh ${SOLIDRAY_BIN} ${IMGDIFF_BIN}
            ${CMAKE_CURRENT_SOURCE_DIR}/scenes/${name}.pov ${CMAKE_CURRENT_SOURCE_DIR}/reference/${name}.png
            ${TEST_OUT} ${width} ${height} ${min_psnr} ${max_visible_share} --min-alpha-psnr ${min_alpha_psnr})
endfunction()

# noise_image_test(NAME WIDTH HEIGHT BLUR MIN_PSNR MAX_MEAN_DIFFERENCE): the same for scenes
# of noise patterns, whose noise is solidray's own: both images are box-blurred by BLUR
# pixels before the PSNR, and the mean colours may differ by at most MAX_MEAN_DIFFERENCE
# (0-255) per channel; the share of visibly different pixels is not limited.
function(noise_image_test name width height blur min_psnr max_mean)
  add_test(NAME image.${name}
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/image_test.sh ${SOLIDRAY_BIN} ${IMGDIFF_BIN}
            ${CMAKE_CURRENT_SOURCE_DIR}/scenes/${name}.pov ${CMAKE_CURRENT_SOURCE_DIR}/reference/${name}.png
            ${TEST_OUT} ${width} ${height} ${min_psnr} 1 --blur ${blur} --max-mean-difference ${max_mean})
endfunction()

# The core renderer's acceptance test: the same picture as POV-Ray 3.7 (PSNR ≥ 35 dB).
image_test(lights_and_highlights 320 240 35 0.01)
# Every primitive and CSG with cut textures, and the demo's golf ball (sphere − 332 dimples).
image_test(primitives_and_csg 320 240 35 0.01)
image_test(golf_ball 320 240 35 0.01)
# union, merge, intersection, difference, inverse, clipped_by, nested (issue: PSNR ≥ 30 dB).
image_test(csg_operations 320 240 30 0.01)
# Materials and light transport (issue 6): mirrors with plain, variable, Fresnel and metallic
# reflection (the same rays as POV-Ray: ≥ 35 dB); glass with refraction, fade and coloured
# shadows; spot, parallel, fading and area lights; jittered circular area lights (POV-Ray
# jitters with a random number generator, so that one is compared loosely).
image_test(mirrors 240 180 35 0.01)
image_test(glass 240 180 35 0.01)
image_test(spot_and_area_lights 240 180 35 0.01)
image_test(soft_shadows 240 180 30 0.05)
# area_illumination on and off: area lights that light from their lightlets (71.7 dB at
# the time of writing) and from their centres; the two references must stay visibly apart
# (25.8 dB), or the pair no longer shows what the flag does.
image_test(area_illumination 240 180 50 0.001)
image_test(area_illumination_off 240 180 50 0.001)
# Parallel and cylinder area lights, whose lightlets are parallel lights along their own lines
# from point_at: their shadows (63.8 dB) and area_illumination (72.8 dB).
image_test(parallel_area_light 240 180 50 0.001)
image_test(parallel_area_illumination 240 180 55 0.001)
image_test(parallel_area_light_orient 240 180 55 0.001)
add_test(NAME image.area_illumination_differs
  COMMAND ${IMGDIFF_BIN} ${CMAKE_CURRENT_SOURCE_DIR}/reference/area_illumination.png
          ${CMAKE_CURRENT_SOURCE_DIR}/reference/area_illumination_off.png --min-psnr 35 --max-visible-share 0.05)
set_tests_properties(image.area_illumination_differs PROPERTIES WILL_FAIL TRUE)
image_test(include_materials 200 150 35 0.01)
# Antialiasing method 1 (+A0.3 -J from the scene's reference line): the refined pixels may
# differ from POV-Ray's at its 32-pixel block borders.
image_test(mirrors_antialiased 240 180 35 0.02)
# General quadrics: ellipsoid, hyperboloid, saddle, cone, cylinder and paraboloid, clipped and
# in CSG (byte-identical to POV-Ray when added).
image_test(quadrics 320 240 35 0.01)
# sky_sphere: layered pigments with the sky's own transformations, seen directly, in a mirror
# and through glass; a transparent sky over the background (identical to POV-Ray when added).
image_test(sky_sphere 240 180 40 0.005)
image_test(sky_sphere_over_background 160 120 40 0.005)
# fog: a constant fog with transmit and a filtering ground fog (declared, up tilted) over a
# checker plane, seen directly, in a mirror, through non-hollow glass and a hollow sphere
# (byte-identical to POV-Ray when added).
image_test(fog 240 180 50 0.001)
# rainbow: a fading arc with filter and transmit over near objects, an overlapping second
# bow, a bow behind the camera in a mirror ball, glass and a fog in front (byte-identical
# to POV-Ray when added).
image_test(rainbow 240 180 50 0.001)
# dispersion: prisms (7 and 3 bands) splitting white stripes into spectra, a ball of strong
# dispersion (12 bands, total internal reflection inside, Fresnel reflection), a dispersive
# ball inside a tinted fading dispersive slab (bands are not split again) and glass.inc's
# I_Glass_Dispersion2 (50.9 dB when added, 54.9 with the fade rule of fade_inside; without
# dispersion 19.6 dB).
image_test(dispersion 240 180 45 0.005)
# fade_inside: an interior's fade dims only what a ray carries out of the faded object
# (glowing and lit balls inside faded ones, a half-transmitting glowing ball, T_Glass1 with
# I_Glass1, a fade_distance without fade_power); identical to POV-Ray, 29.1 dB when every
# colour met inside was faded and fade_power 0 did nothing.
image_test(fade_inside 160 120 60 0.001)
# fade_nested: a faded glass box with Fresnel reflection inside a clear sphere (Fresnel
# reflects nothing back inside the innermost of nested interiors) and a tinted faded box
# whose total internal reflections are faded; 77.6 dB against POV-Ray, 25.4 dB before.
image_test(fade_nested 160 120 60 0.001)
# caustics: faked caustics in the shadows of glass balls (two tightnesses, a gradient normal,
# a tinted filtering and transmitting ball) and a box (49.6 dB when added: one edge pixel).
image_test(caustics 240 180 45 0.001)
# double_illuminate: discs, a union, triangles lit from behind; a thin box shadowed by its far face.
image_test(double_illuminate 160 120 50 0.001)
# diffuse Front, Back: leaves lit from behind and in front, a no_shadow sphere, a thin box in its own
# shadow, double_illuminate taking the front amount alone, diffuse albedo (∞ dB: identical to POV-Ray).
image_test(diffuse_back 160 120 50 0.001)
# Subsurface transport's diffusion term: a translucent sphere and thin slab lit from one side. Both
# renderers' sampling noise differs, so blurred by 4: 37.6 dB, mean colours 1.6 apart (without the
# transport: 23.1 dB blurred, mean colours 10.2 apart; 21.5 dB unblurred, 27.8 now).
noise_image_test(subsurface 160 120 4 35 2.5)
# average texture_map (each entry lit on its own, weighted) and average normal_map (weighted normals).
image_test(average_maps 160 120 50 0.001)
# material_map: palette indices and red samples choosing textures (modulo the count), once, map_type 1.
image_test(material_map 160 120 50 0.001)
# tiling 1: squares on the x–z plane through colour maps.
image_test(tiling 160 120 50 0.001)
# tilings 2 … 24: twelve of them on flat boxes (98.7 dB when added: only rounding differs).
image_test(tilings 320 240 60 0.001)
# pavement: the single cells, rhombs and dominoes (identical to POV-Ray's render when added).
image_test(pavement 320 240 60 0.001)
# negative_transmit: a negative transmit takes the background away (transmitfx.pov's
# trick; 16.8 dB before, when such surfaces were opaque; 89.7 dB when added).
image_test(negative_transmit 160 120 50 0.001)
# iridescence: thin-film colours of three thicknesses under two lights, with phong and
# specular highlights, a leopard normal, an amount above 1, a plane at grazing angles and
# irid_wavelength set (75.5 dB when added, one step at most; 24.2 dB with irid ignored).
image_test(iridescence 240 180 60 0.001)
# parametric: a Moebius strip, a torus and a sphere cut open by a sphere container (39.5 dB
# when added: silhouette pixels, where POV-Ray stops its subdivision at `accuracy`).
image_test(parametric 240 180 35 0.005)
# Shadow rays that end on a surface: lights in the planes of a room's ceiling and wall
# (radiosity/cornell.pov's problem), a ball and a cube resting on the floor, a filtering pane.
# Measured 84.9 dB, no visibly different pixel (13.9 dB before shadow rays ignored what lies
# within 0.001 of their ends).
image_test(shadows 160 120 80 0.001)
# How far rays reach (docs/scene-language.md): far spheres, triangles and a thin cylinder are
# not drawn, a far box is; a far sphere casts no shadow, a far box does. Identical to
# POV-Ray's render (9.6 dB before solidray dropped far crossings).
image_test(far_objects 160 120 80 0.001)
# Light sources inside objects follow the object's later transformations, one set per copy
# of a declared object: lamps placed twice, a union of only spotlights, a nested union with
# an area light and its looks_like, a difference holding a parallel light, an unused one.
# Measured 92.9 dB, no visibly different pixel (22.7 dB before, without the unused declared
# light that solidray then added at its declaration: 7.2 dB with it).
image_test(lights_in_objects 200 150 85 0.001)
# uv_mapping: uv checkers on a sphere, a box, a torus, a mesh2 and a bicubic_patch, moved after
# their textures, a CSG whose surfaces take their primitives' uv, and a uv-mapped gradient with
# a uv-mapped ripples normal (40.0 dB when added, the rest being the ripples normal's
# sources; 43.9 dB with POV-Ray's measured wave sources).
image_test(uvmap 240 180 41 0.005)
# uv_mapping as an object modifier on a bicubic_patch, a sphere and a box (40.7 dB when added;
# 18.5 dB while the modifier was ignored).
image_test(uvmap_object_modifier 160 120 38 0.005)
# Mesh textures: a mesh2 texture_list per face and per vertex, textures of single mesh
# triangles, uv-mapped lathe, sor and mesh2 (81.5 dB when added).
image_test(mesh_textures 240 180 70 0.001)
# Shadows through a uv-mapped transmitting checker and a per-vertex textured mesh2 triangle
# (79 dB when added).
image_test(uvmap_shadows 160 120 70 0.001)
# Media (POV-Ray's method 3 sampling, deterministic: jitter 0): an emitting ball with a
# spherical density through a colour map, an absorbing box (its shadow too) and a ball with
# two media, one with a density_map: 50.9 dB, 0.002 % visibly different pixels.
image_test(media 240 180 49 0.001)
# light_group: groups, a nested group, global_lights on and off, a light in a plain union
# (identical to POV-Ray when added; 19.1 dB while light_group was skipped).
image_test(light_group 240 180 60 0.001)
# Two copies of a declared light_group are groups of their own (identical to POV-Ray when
# added; 29.8 dB while the copies shared one group).
image_test(light_group_copies 160 120 60 0.001)
# A camera inside a hollow sphere of media (55.9 dB, 0.01 % when added; 15.6 dB before camera
# rays started inside the objects holding the eye) and inside a glass box (identical; 13.8 dB
# before).
image_test(camera_inside_media 160 120 52 0.001)
image_test(camera_inside_glass 160 120 60 0.001)
# Media in CSG interiors (a difference in two pieces, a union of overlapping spheres): 64.1 dB,
# 0.016 %.
image_test(media_csg 160 120 60 0.001)
# Scattering media: a spotlight's beam in isotropic media with a sphere's shadow, a box of
# Henyey-Greenstein media lit from behind, a media_interaction off light: 50.0 dB, 0.005 %.
image_test(media_scattering 240 180 48 0.001)
# Atmospheric media (Mie haze) with a spotlight cone, a media_interaction off light, a
# media_attenuation light, a hollow box it fills and a solid sphere: 41.0 dB, 1.2 % (the
# cone is a little brighter than POV-Ray's where a second light also scatters: POV-Ray's
# lights do not add there, see docs/scene-language.md; each light alone matches to 46.6
# and 54.0 dB).
image_test(media_atmosphere 240 180 39 0.02)
# Flat boxes (two equal corner coordinates), drawn as POV-Ray draws them: rectangles (the
# same bytes as POV-Ray when added; before, they were not drawn: 15.3 dB).
image_test(survey_flat_box 160 120 60 0.001)

# Normals of value patterns at the large amounts of POV-Ray's textures/patterns examples
# (onion 3.6, gradient y 3): 31.4 dB, 2.1 % visibly different pixels when added, along the
# patterns' wrap-around lines, where the samples straddle the jump (22.3 dB, 49 % before,
# with a slope factor three times POV-Ray's). 48.3 dB, 0.2 %, once the samples took POV-Ray's
# tetrahedron (normal.cpp).
image_test(survey_pattern_normals 160 120 45 0.005)

# Total internal reflection in mirroring glass: one mirror ray, as in POV-Ray (53.7 dB,
# one pixel visibly different when added; 20.4 dB before, with the finish's mirror ray too).
image_test(survey_total_internal 160 120 50 0.001)

# Turbulent fogs, whose noise is solidray's own: 41.3 dB blurred by 4 pixels, 40.2 dB
# unblurred, mean colour 0.41 of 255 when added (28.5 dB and 6.9 with the turbulence left out).
noise_image_test(fog_turbulence 240 180 4 38 1.2)
# Focal blur (scene/focal_blur.hpp): POV-Ray's lens samples are random and its adaptive test
# its own, so the pictures are compared blurred by 2 pixels: 48.5 dB (38.5 dB unblurred), mean
# colour 0.10 of 255 when added; drawn sharp (the feature ignored) 27.4 dB and 4.0.
noise_image_test(focal_blur 240 180 2 45 0.5)
# bokeh { pigment }: the lens shaped by a pigment (an L on a dim square); POV-Ray's samples
# are its own, so compared blurred like focal_blur.
noise_image_test(bokeh 160 120 4 34 0.5)
# A camera normal (onion rings) tilting every camera ray: 22.5 dB, 4.8% of the pixels visibly
# different when added, all on the rings' one-pixel edges where the pattern jumps (12.1 dB
# and 56% with the normal ignored); 26.7 dB and 2.1% with POV-Ray's tetrahedron of samples.
image_test(camera_normal 240 180 25 0.03)
# A waves camera normal on a camera turned by look_at: the tilt in scene coordinates
# (identical to POV-Ray's render when added; 7.9 dB before, with solidray's own wave
# sources and the tilt in the camera's frame).
image_test(camera_normal_turned 160 120 80 0.001)
image_test(function_normal 240 180 50 0.002)
image_test(grey_output 160 120 80 0.0005)
# Radiosity (render/radiosity.hpp): its sampling is solidray's own (a cache filled on fixed
# pretrace grids, hashed rotations of one set of directions), POV-Ray's its own, so the
# pictures are compared blurred by 2 pixels. Measured against POV-Ray 3.7: a room lit by
# one light, two bounces, colour bleeding and a mirror 50.1 dB (mean colour difference
# 0.15); a glowing sphere as the only light with brightness 2, gray_threshold and normal on,
# beside a no_radiosity one that lights nothing, 49.3 dB (0.10; 26.1 dB if no_radiosity were
# ignored); rad_def.inc's Rad_Settings under a sky_sphere 46.5 dB (0.32). Without radiosity
# they measure 21.5, 9.4 and 12.6 dB.
noise_image_test(radiosity 160 120 2 48 0.5)
noise_image_test(radiosity_emission 160 120 2 47 0.5)
noise_image_test(radiosity_rad_def 160 120 2 44 0.7)
# Media and radiosity: gathering rays pass media by unless `radiosity { media on }` — an
# emitting ball lights nothing by default (54.7 dB blurred, mean colour 0.02; 21.0 dB and 27.6
# while gathering rays saw media) and the floor and wall around it with media on (45.8 dB, 0.07).
noise_image_test(radiosity_media_off 160 120 2 50 0.3)
noise_image_test(radiosity_media_on 160 120 2 42 0.4)
# Photons (render/photon_shooting.hpp, photon_map.hpp): a glass ball's caustic and full
# shadow, a mirror's reflected light, a light that shoots none. The photons are shot on
# solidray's own grid, so the pictures are compared blurred by 2 pixels: 56.1 dB (mean
# colour difference 0.10) when added, 49.2 dB unblurred; without photons 29.9 dB.
noise_image_test(photons 160 120 2 52 0.3)
# photons_no_image: no_image photon targets (two glass balls, a mirror): photons pass them
# by and they shadow as without photons, as in POV-Ray (identical; 14.4 dB when solidray
# gave the glass balls the black shadow of a refracting target).
image_test(photons_no_image 160 120 60 0.001)
# photon_targets_overlap: targets that overlap as seen from the light (a glass ball behind
# another, a glass ball behind a mirror plate) and a target behind a clear ball that is no
# target: a photon aimed at a target goes on only where it meets that target first
# (render/photon_shooting.cpp). 41.7 dB blurred by 2 pixels (colour difference 0.23),
# 40.1 dB unblurred; 27.2 dB (4.60) when every target's photons were all followed.
noise_image_test(photon_targets_overlap 160 120 2 39 0.4)
# dispersion_photons: a dispersive glass ball's caustic with coloured fringes (photons split
# into bands as POV-Ray's), blurred by 2 pixels: 43.6 dB, mean colour difference 0.34 when
# added (35.3 dB and 1.42 with neither rays nor photons dispersed).
noise_image_test(dispersion_photons 160 120 2 40 0.8)
# photons_pass_through: photons keep the interiors of the pass_through objects they pass (two
# target slabs inside a pass_through sphere of ior 1.3 that holds the floor: the photons
# enter them from ior 1.3), and leaving the innermost of nested interiors lose nothing to a
# Fresnel reflection, as POV-Ray's; blurred by 2 pixels 39.5 dB, mean colour difference 0.95
# (27.7 dB and 3.29 before; 33.9 dB unblurred, 26.1 before).
noise_image_test(photons_pass_through 160 120 2 37 1.5)
# media_photons: photons stored in fog (photons { media 100 }): a spotlight's beam focused by
# a glass ball, and one reflected by a mirror into Henyey-Greenstein fog with extinction,
# lit only by their photons. The photons' jitter is solidray's own: 44.2 dB blurred by 2
# pixels (38.3 dB unblurred), mean colour difference 0.57 when added; 11.2 dB and 37.9 before
# (media photons ignored: the fog black).
noise_image_test(media_photons 160 120 2 42 0.8)
# A declared sky from skies.inc (S_Cloud1, noise clouds) extended by a tint layer and a turn:
# 29.0 dB blurred by 8 pixels, 26.9 dB unblurred, mean colour 0.75 of 255 when added.
noise_image_test(sky_sphere_declared 240 180 8 27 2)
# texture_map and list patterns of textures, each entry lit with its own finish and normal
# and the results blended (40.8 dB when added, the rest being the ripples normal's sources;
# 76.2 dB with POV-Ray's measured wave sources).
image_test(texture_maps 320 240 70 0.001)
# radial without a colour map: POV-Ray's own hue wheel (54.6 dB when added; it was a grey ramp).
image_test(radial_default_map 160 160 40 0.005)
# Orthographic camera: the view given by right and up, and by angle and the look_at distance.
image_test(orthographic_camera 240 180 35 0.01)
image_test(orthographic_camera_angle 240 180 35 0.01)
# conserve_energy on opaque, glass, coloured-reflection and half-transparent balls (77 dB when
# added: POV-Ray 3.7 dims only the transmitted light by the reflection).
image_test(conserve_energy 240 180 40 0.005)
# A cylinder light's beam (radius, falloff, tightness in units) and a looks_like bulb that
# casts no shadow (99 dB when added).
image_test(cylinder_and_looks_like_lights 240 180 40 0.005)
# projected_through windows for a point, an area and a spotlight, with blockers below, above
# and inside them (byte-identical to POV-Ray when added).
image_test(projected_through 240 180 50 0.001)
# warp { cubic }: an image map, a checker of the net's faces and a function on a sphere, a box
# and a torus (byte-identical to POV-Ray when added).
image_test(cubic_warp 240 180 50 0.001)
# TIFF image maps from solidray's own reader: LZW with Predictor 2, 16-bit big-endian
# PackBits, RGBA, WhiteIsZero grey, palette (identical to POV-Ray when added).
image_test(tiff_images 240 120 50 0.001)
# File_Gamma=2.2: a power-law encoding of the file instead of sRGB (identical when added).
image_test(file_gamma 160 120 45 0.001)
# poly/cubic/quartic/polynomial in POV-Ray's coefficient order (44 dB when added).
image_test(poly_surfaces 320 240 35 0.01)
# Subtracted discs cut along their whole plane (a disc's inside is the half-space behind it);
# identical to POV-Ray when added, 19.1 dB before the fix.
image_test(disc_cutters 240 180 40 0.005)
# superellipsoid { <e, n> }: rounded box, sphere, pillow, double pyramid, star, turned, in CSG
# (101.8 dB when added).
image_test(superellipsoids 320 240 40 0.005)
image_test(splines 320 240 40 0.005)
# isosurface { function { … } } with functions.inc's torus, a user function, box and sphere
# containers, open, threshold (48.3 dB when added; the difference is at silhouettes, where
# POV-Ray's and solidray's root searches stop within `accuracy` of each other).
# blob: merged spheres, a cylinder component, a negative one, turned components, sturm, a
# blob in CSG (identical to POV-Ray's render when added).
image_test(blobs 320 240 40 0.005)
# blob component textures: colours blended by the components' shares of the field (negative
# ones by magnitude, untextured ones bringing the blob's), component textures moved by the
# component's transformations after them (62 dB against POV-Ray when added; 12 dB before).
image_test(blob_textures 320 240 40 0.005)
# sor: a vase, an open goblet, a turned one with sturm in a difference (93.3 dB when added).
image_test(sors 320 240 40 0.005)
# sphere_sweep: a linear_spline tube of varying radius, a b_spline coil, a cubic_spline, one in
# a difference, under two lights (97.0 dB when added).
image_test(sphere_sweeps 320 240 40 0.005)
# ovus: eggs pointed up and down, one that is its top sphere, one turned, one in a difference
# (97.0 dB when added).
image_test(ovus 320 240 40 0.005)
# lemon (POV-Ray 3.7.1, not in Debian's 3.7.0): the reference is solidray's render, checked
# against POV-Ray isosurfaces of the same lemons (67.8 dB when added).
image_test(lemons 320 240 40 0.005)
# prism: a linear frame (even-odd), an unclosed polygon, a bezier_spline outline, a conic
# sweep, an open one, one in CSG (97.0 dB when added).
image_test(prisms 320 240 40 0.005)
# text: timrom with kerning, cyrvetic with an offset, crystal rotated, built-in font 0, text in a
# difference and an intersection, one seen from behind (56.2 dB when added).
image_test(text 320 240 40 0.005)
# lathe: a cubic_spline vase with an open mouth, a linear profile, a bezier_spline pod, one in
# a difference (identical to POV-Ray's render when added).
image_test(lathes 320 240 40 0.005)
# quadratic_spline and cubic_spline prisms (POV-Ray's documented frame with control points,
# one in a difference, a conic one) and quadratic_spline lathes (identical to POV-Ray's
# render when added).
image_test(spline_prisms 320 240 40 0.005)
# mandel, julia, magnet (exterior and interior types, exponents) and spiral1 (98.8 dB when
# added: a few pixels one level apart).
image_test(fractal_patterns 320 240 40 0.005)
# square and triangular (colours, pigment entries, textures) and spiral2 (waves, negative arms):
# identical to POV-Ray's render when added.
image_test(block_patterns 320 240 60 0.001)
# density_file: a 16-bit DF3 grid with interpolate 0, 1 and 2, spiral.df3 tricubic, and as
# emitting media (63.2 dB when added: the patterns are identical, the media differ slightly).
image_test(density_file 320 240 50 0.002)
# pigment_pattern choosing pigments, colours and textures (84.3 dB when added).
image_test(pigment_pattern 160 120 40 0.005)
# no_image and no_reflection on whole objects, a mirror, glass (97.0 dB when added).
image_test(no_image_no_reflection 320 240 40 0.005)
# polygon: a concave star of 2-D points, a frame and two overlapping squares (even-odd), a
# tilted unclosed one, two in a union (94.0 dB when added).
image_test(polygons 320 240 40 0.005)
# height_field: 8-bit grey hills flat and smooth with water_level, a smooth 16-bit ripple, one
# in an intersection (from a PGM), one cut from a box, one from a function (images by
# tests/scenes/make_height_field_png.py; 50.0 dB when added: trace() points and normals agree
# with POV-Ray's to 3e-8, and what differs is the shading of smooth normals on steep fields).
image_test(height_field 320 240 45 0.005)
# Height fields from TIFF files: grey, palette (its indices: 24.1 dB when the colours were
# read), 8- and 16-bit RGB (57.5 dB when added).
image_test(height_field_tiff 240 180 50 0.001)
image_test(isosurfaces 320 240 40 0.005)
# functions.inc's internal functions in isosurfaces: f_helix1, f_torus2, f_superellipsoid,
# f_heart, f_spiral, a swept f_witch_of_agnesi_2d (57.6 dB when added; the difference is at
# silhouettes, where the root searches stop within `accuracy` of each other).
image_test(internal_functions 320 240 45 0.005)
# More of them: f_spikes on a sphere, a woven f_mesh1, f_dupin_cyclid and f_comma, with the
# parameters of POV-Ray's isosurface templates, and a grooved f_helical_torus (56.9 dB when
# added), kept small for ASan runs.
image_test(internal_functions_2 160 120 45 0.005)
# julia_fractals: quaternion sqr/cube, a slice, hypercomplex, a coarse precision: 39.0 dB,
# 1.3 % of the pixels visibly different (silhouette and self-shadow pixels of the rough
# surfaces, where POV-Ray's numbers differ from solidray's by ~10⁻⁷); 32.9 dB and 2.3 %
# while rays stepped 1/precision everywhere instead of by POV-Ray's distance estimates.
image_test(julia_fractals 320 240 37 0.02)
# pigment { function { … } }, pattern functions (onion, leopard) as a pigment and in an
# isosurface, a pigment function's components shaping one (64.2 dB when added).
image_test(function_patterns 320 240 40 0.005)
image_test(spherical_camera 320 240 40 0.005)
image_test(fisheye_camera 320 240 40 0.005)
image_test(omnimax_camera 320 240 40 0.005)
image_test(ultra_wide_angle_camera 320 240 40 0.005)
image_test(panoramic_camera 320 240 40 0.005)
image_test(cylinder_1_camera 320 240 40 0.005)
image_test(cylinder_2_camera 320 240 40 0.005)
image_test(cylinder_3_camera 320 240 40 0.005)
image_test(cylinder_4_camera 320 240 40 0.005)
# mesh_camera: distribution 0 with two rays a pixel from a perspective mesh of one face per
# pixel, black rows where the faces run out (44.1 dB when added: a row of rays along a
# checker edge); distribution 3 baking a smooth uv-mapped ball (39.0 dB when added: the
# ball's shading at a few face edges).
image_test(mesh_camera 160 120 40 0.005)
image_test(mesh_camera_uv 160 120 36 0.01)
# polys as CSG operands: intersection, difference, inverse (75 dB when added).
image_test(poly_csg 320 240 40 0.005)
# triangle, smooth_triangle, mesh of triangles, a triangle in a union (80 dB when added).
image_test(triangles 320 240 40 0.005)
# mesh2 (smooth, declared once and instanced twice), a closed mesh2 with inside_vector in a
# difference, a mesh { } of flat and smooth triangles (58 dB when added).
image_test(meshes 320 240 40 0.005)
# Interpolated normals that face away from the viewer while the true surface faces it:
# meshes with vertex normals on both sides of their triangles, lit from beyond the surface,
# highlights, a mirror, a smooth height_field edge-on (56.7 dB when added; 15.9 dB before
# vertex normals kept their side and rays left smooth surfaces along their own direction).
image_test(smooth_normals 160 120 45 0.005)
# bicubic_patch intersected exactly against POV-Ray's 32×32 tessellation (51 dB when added).
image_test(bicubic_patches 320 240 35 0.01)
# nurbs_patch (a solidray extension): a rational NURBS sphere, open cylinder and torus against
# POV-Ray's own sphere, cylinder and torus (tests/scenes/nurbs_quadrics_povray.pov; 53.5 dB
# when added).
image_test(nurbs_quadrics 240 180 40 0.005 nurbs_quadrics_povray)
# Pigment patterns without noise (checker, hexagon, brick, gradient, radial, onion, leopard,
# spherical, cylindrical, planar, boxed), wave types, frequency and phase, colour maps with
# filter/transmit, pigment_map and checker of pigments (80 dB when added).
image_test(patterns 320 240 40 0.005)
# slope, quilted, the object pattern, the tiles texture and the warps repeat, black_hole,
# planar, cylindrical, spherical and toroidal (101.8 dB when added).
image_test(warps_and_patterns 320 240 60 0.001)
# The quilted normal's own tilt, lit, and a slope pigment under it (identical to POV-Ray's
# render when added; one pixel differs, 71.0 dB, since shadow rays ignore 0.001 at their ends).
image_test(quilted_normals 240 180 60 0.001)
# The facets normal (size and coords forms), whose facets come from solidray's own hash:
# compared blurred by 8 pixels (35.9 dB when added; unblurred 27.9 dB) and by mean colour
# (0.8 of 255 when added).
noise_image_test(facets_normals 240 180 8 33 2)
# Noise patterns (bozo, spotted, marble, wood, agate, granite, wrinkles, crackle, ripples,
# waves, warp { turbulence }, turbulence with octaves/omega/lambda) on solidray's own noise:
# compared blurred by 8 pixels (28.1 dB when added; unblurred 16.7 dB) and by mean colour
# (1.2 of 255 when added).
noise_image_test(noise_patterns 320 240 8 26 3)
# ripples and waves around POV-Ray's measured wave sources (src/scene/wave_sources.hpp): a
# ripples pigment with frequency and phase (95.7 dB when added; 22.0 dB with solidray's own
# sources), a waves normal and a ripples normal (95.7 dB; 29.5 before), and scaled, rotated
# and translated pigments and normals with number_of_waves 3 (48.9 dB; 20.3 before).
image_test(wave_ripples_pigment 160 120 80 0.001)
image_test(wave_waves_normal 160 120 80 0.001)
image_test(wave_patterns_transformed 160 120 44 0.005)
# List patterns as normals with a bump amount (checker, hexagon, brick, square, triangular):
# the entry number differentiated numerically (identical to POV-Ray's render when added;
# 23.6 dB while they were ignored).
image_test(list_pattern_normals 200 150 80 0.001)
# Normals: bumps, dents, wrinkles, ripples, waves, a gradient normal, amounts and bump_size,
# lit (34.4 dB blurred by 8 pixels, unblurred 24.3 dB; mean colour 0.3 of 255 when added;
# 36.2 dB blurred, 28.5 unblurred, 0.07 with POV-Ray's wave sources: the rest is the noise).
noise_image_test(normals 320 240 8 33 1)
# Layered textures: filter and transmit layers over opaque ones, a declared layered texture,
# woods.inc's T_Wood3 (51 dB when added).
image_test(layered_textures 240 180 40 0.01)
# Layered textures whose layers have finishes of their own: a top layer's phong over an opaque
# stone, a floor with reflection on its filtering top layer, an opaque bottom layer's phong
# and reflection through a red filter (52.4 dB when added; 17.1 dB when every layer took
# one finish).
image_test(layered_finishes 200 150 45 0.005)
# Layered textures whose layers have normals of their own: on the top layer only, on the bottom
# only, on both with an untilted middle layer, two reflecting layers with different normals,
# a normal added to a declared layered texture, a glass whose top layer bends the refraction
# (58.2 dB when added; 30.3 dB when every layer took the bottom layer's normal).
image_test(layered_normals 200 150 52 0.002)
# Mirror rays a tilted normal would send below the surface: mirrored again about the surface,
# or the untilted mirror where the tilted normal faces away (identical to POV-Ray when added;
# 8.5 dB before, those rays bounced inside the surface and came back black).
image_test(mirror_below_surface 200 150 60 0.001)
# Refraction under normals tilted far from the surface's: by the tilted normal turned to face
# the ray, leaving on the side the ray heads to (identical to POV-Ray when added; 11.2 dB
# before).
image_test(refraction_tilted_normal 200 150 60 0.001)

# Alpha output (+UA, docs/scene-language.md "Alpha output"). A #version 3.7 scene with a sky
# that fades to clear over the default (clear) background, transmitting, filtering,
# refracting, mirror and opaque balls, highlights on glass (their greyscale makes it
# opaque): 94.7 dB colour, the alpha the same bytes as POV-Ray's.
alpha_image_test(alpha_output 200 150 60 0.001 50)
# A #version 3.6 scene (its background all clear) with a fog of transmit 0.4 and
# antialiasing, which refines where the alpha differs: 60.2 dB colour, 55.1 dB alpha (four
# pixels on one ball's edge that solidray refines and POV-Ray does not, with or without +UA:
# an antialiasing difference, not alpha's).
alpha_image_test(alpha_fog_antialiased 160 120 50 0.005 45)
# Highlights on glass make it opaque by their greyscale, per pixel after antialiasing (per
# sample it was 52.4 dB alpha): 87.8 dB colour, 57.4 dB alpha (antialiasing's choices at a
# few edge pixels).
alpha_image_test(alpha_highlights 96 96 60 0.002 50)

add_test(NAME cli.exit_codes_and_errors
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh ${SOLIDRAY_BIN} ${CMAKE_CURRENT_SOURCE_DIR} ${TEST_OUT}/cli)
add_test(NAME render.same_bytes_for_1_and_2_threads
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/threads_test.sh ${SOLIDRAY_BIN} ${PROJECT_SOURCE_DIR}/scenes/golfball.pov
          ${TEST_OUT}/threads)
# Subsurface transport samples from hashes of the shaded point: the same with 1 and 2 threads.
add_test(NAME render.same_bytes_for_1_and_2_threads_subsurface
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/threads_test.sh ${SOLIDRAY_BIN} ${CMAKE_CURRENT_SOURCE_DIR}/scenes/subsurface.pov
          ${TEST_OUT}/threads_subsurface)
# The nurbs_patch example scene (rational and free-form NURBS) renders, the same with 1 and 2 threads.
add_test(NAME render.same_bytes_for_1_and_2_threads_nurbs
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/threads_test.sh ${SOLIDRAY_BIN} ${PROJECT_SOURCE_DIR}/scenes/nurbs.pov
          ${TEST_OUT}/threads_nurbs)
# Height fields: the grid walk, smooth normals, water_level and CSG.
# Dispersion: every band of every pixel is traced in a fixed order, whatever the threads.
add_test(NAME render.same_bytes_for_1_and_2_threads_dispersion
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/threads_test.sh ${SOLIDRAY_BIN} ${CMAKE_CURRENT_SOURCE_DIR}/scenes/dispersion.pov
          ${TEST_OUT}/threads_dispersion)
add_test(NAME render.same_bytes_for_1_and_2_threads_dispersion_photons
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/threads_test.sh ${SOLIDRAY_BIN} ${CMAKE_CURRENT_SOURCE_DIR}/scenes/dispersion_photons.pov
          ${TEST_OUT}/threads_dispersion_photons)
add_test(NAME render.same_bytes_for_1_and_2_threads_height_field
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/threads_test.sh ${SOLIDRAY_BIN} ${CMAKE_CURRENT_SOURCE_DIR}/scenes/height_field.pov
          ${TEST_OUT}/threads_height_field)
# Native Embree triangles, instanced meshes and a mesh solid in CSG.
add_test(NAME render.same_bytes_for_1_and_2_threads_meshes
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/threads_test.sh ${SOLIDRAY_BIN} ${CMAKE_CURRENT_SOURCE_DIR}/scenes/meshes.pov
          ${TEST_OUT}/threads_meshes)
# Text (glyph spans merged per ray through thread-local scratch) in CSG.
add_test(NAME render.same_bytes_for_1_and_2_threads_text
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/threads_test.sh ${SOLIDRAY_BIN} ${CMAKE_CURRENT_SOURCE_DIR}/scenes/text.pov
          ${TEST_OUT}/threads_text)
# The same with antialiasing, sub-pixel jitter and a jittered area light.
add_test(NAME render.same_bytes_for_1_and_2_threads_antialiased
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/threads_test.sh ${SOLIDRAY_BIN} ${CMAKE_CURRENT_SOURCE_DIR}/scenes/soft_shadows.pov
          ${TEST_OUT}/threads_aa +A0.1 +R2 +J)
# Media with jittered samples (seeded from each ray) in objects and the atmosphere.
add_test(NAME render.same_bytes_for_1_and_2_threads_media
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/threads_test.sh ${SOLIDRAY_BIN} ${CMAKE_CURRENT_SOURCE_DIR}/scenes/media_jitter.pov
          ${TEST_OUT}/threads_media)
# Fog and turbulent fog (the turbulence's noise at each ray segment) with antialiasing.
add_test(NAME render.same_bytes_for_1_and_2_threads_fog
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/threads_test.sh ${SOLIDRAY_BIN} ${CMAKE_CURRENT_SOURCE_DIR}/scenes/fog_turbulence.pov
          ${TEST_OUT}/threads_fog +A0.1 +R2)
# Shadow rays ending on surfaces, with antialiasing: the per-thread shadow hints (the last
# blocker per light, tried first) see other rays in another order and must not change a pixel.
add_test(NAME render.same_bytes_for_1_and_2_threads_shadows
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/threads_test.sh ${SOLIDRAY_BIN} ${CMAKE_CURRENT_SOURCE_DIR}/scenes/shadows.pov
          ${TEST_OUT}/threads_shadows +A0.1 +R2)
# Media lit through a palette image's clear pixels.
add_test(NAME render.same_bytes_for_1_and_2_threads_image_map_palette_media
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/threads_test.sh ${SOLIDRAY_BIN} ${CMAKE_CURRENT_SOURCE_DIR}/scenes/image_map_palette_media.pov
          ${TEST_OUT}/threads_image_map_palette_media)
# Image maps of every file type, with alpha and transmit through them.
add_test(NAME render.same_bytes_for_1_and_2_threads_image_formats
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/threads_test.sh ${SOLIDRAY_BIN} ${CMAKE_CURRENT_SOURCE_DIR}/scenes/image_formats.pov
          ${TEST_OUT}/threads_image_formats)
# Radiosity: the pretrace's batches, the final pass's tile-local samples and antialiasing.
add_test(NAME render.same_bytes_for_1_and_2_threads_radiosity
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/threads_test.sh ${SOLIDRAY_BIN} ${CMAKE_CURRENT_SOURCE_DIR}/scenes/radiosity.pov
          ${TEST_OUT}/threads_radiosity +A0.1 +R2)

# Alpha output: the background shares are traced, refined and averaged in a fixed order too.
add_test(NAME render.same_bytes_for_1_and_2_threads_alpha
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/threads_test.sh ${SOLIDRAY_BIN} ${CMAKE_CURRENT_SOURCE_DIR}/scenes/alpha_output.pov
          ${TEST_OUT}/threads_alpha +UA +A0.1 +R2 +J +FN16)

# Photons: shot in a fixed order with hashed jitter, gathered by every tile.
add_test(NAME render.same_bytes_for_1_and_2_threads_photons
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/threads_test.sh ${SOLIDRAY_BIN} ${CMAKE_CURRENT_SOURCE_DIR}/scenes/photons.pov
          ${TEST_OUT}/threads_photons +A0.1 +R2)

# Debian's povray-examples package (issue 5): at least 90% of its scenes parse with
# --parse-only. Skipped when the package is not installed (scripts/install-deps installs it).
add_test(NAME language.povray_examples_parse
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/povray_examples.sh ${SOLIDRAY_BIN} 90 /usr/share/doc/povray/examples 2)
set_tests_properties(language.povray_examples_parse PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
# image_map pigments: planar (repeating, once, interpolate 2, transmit all), spherical and
# cylindrical maps of a small PNG (tests/scenes/make_image_map_png.py); identical to POV-Ray
# when added.
image_test(image_map 320 240 40 0.005)
# Image pixels whose edges fall exactly on render pixel centres (image_map, image_pattern,
# bump_map; once, planar): a boundary takes the pixel right of / above it, and a once image's
# edges u = 1, v = 1 read the first column and bottom row. 21.8 dB before (the last column
# and row were read there), identical after.
image_test(image_map_edges 64 32 60 0.001)
# orthographic_rounding: an orthographic camera at 72x54 whose pixel centres lie exactly on
# texel corners; its ray starts rounded as POV-Ray's: 13.4 dB before, identical after.
image_test(orthographic_rounding 72 54 60 0.001)
# templates: meshmaker.inc's p_Lathe (a spline called in a function body, u and v the
# parameters) and Coons patch (#while (J <= 1) stepping by 1/50, which needs POV-Ray's 1e-10
# tolerance of <=): 89.3 dB, two pixels one or two steps apart, when added.
image_test(templates 240 180 70 0.001)
# image_map's palette entries (filter N, F / transmit N, T, in their order with `all`) over a
# checkered wall and in a shadow, and a palette image read under #version 3.6 (linear values):
# 101.8 dB, one channel one step apart, when added.
image_test(image_map_palette 320 240 80 0.001)
# Light shafts in media through a palette image's clear entry (as POV-Ray's media3.pov):
# 46.7 dB, 0.05% of pixels visibly different, when added (main before it: 17.5 dB).
image_test(image_map_palette_media 240 180 44 0.002)
# Every other file type an image_map reads (tests/scenes/make_image_formats.py): a JPEG by
# keyword and by extension, a GIF with a transparent entry and a filtered one, an HDR, an RGBA
# PNG plain and with transmit all, a 32-bit TGA with alpha, image_pattern's use_alpha
# (identical to POV-Ray when added).
image_test(image_formats 320 240 60 0.001)
# image_pattern: the brightness of the same PNG through a colour map and a pigment map
# (identical to POV-Ray when added).
image_test(image_pattern 240 120 40 0.005)
# bump_map normals from the image tests' PNGs: colour heights, interpolated, palette indices,
# a ball with a once map, a turned tile, a floor along y (55.2 dB, one pixel visibly
# different, when added).
image_test(bump_maps 240 180 48 0.001)
# slope_map and accuracy on onion, mandel, leopard and sine-wave gradient normals (89.3 dB,
# none visibly different, when added).
image_test(normal_slopes 240 180 60 0.001)
# no_shadow on CSG parts: a union's part casts no shadow, a merge's, intersection's or
# difference's does (identical to POV-Ray when added; 24.2 dB while every part cast one).
image_test(no_shadow_parts 240 180 50 0.001)
# interior_texture: inside surfaces through a clipped_by hole, an open cylinder and a mirror
# "infinity box" (filter-1 outside, in a union beside a no_shadow part), lone triangles with
# and without transformations, mirrored, smooth, a mesh, a polygon, a disc and a difference's
# cut face (57.3 dB, 0.002 % visibly different when added; 20.1 dB while interior_texture
# was ignored).
image_test(interior_texture 240 180 55 0.001)
# bounded_by where POV-Ray 3.7 keeps it (a poly, a union, a difference and a union holding a
# bounded quartic, each cut to its bound's outline), a ball whose dropped bound still culls
# rays by its box, and a split union whose bound does nothing (35.8 dB, 0.42 % visibly
# different when added; 14.7 dB while bounded_by was ignored). What differs is in the mirror:
# POV-Ray's reflected rays see the split union cut by its bound, its camera rays do not.
image_test(bounded_by 240 180 33 0.01)
