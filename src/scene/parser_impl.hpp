#pragma once

// The parser/evaluator behind parse_scene_file. Internal to src/scene.
//
// POV-Ray's language is evaluated as it is read, so the parser is a recursive-descent
// evaluator over a cursor that lexes its tokens on demand (lexer.hpp). Its methods are split by layer:
//   parser_input.cpp        the token cursor: a stack of frames (main file, include files,
//                           macro bodies), one token of lookahead, skipping of #if branches
//   parser_directives.cpp   #declare, #if, #while, #for, #switch, #macro, #include, … and
//                           macro calls — run by the input layer, so they work anywhere
//   parser_expressions.cpp  numeric/string expressions and colours
//   parser_functions.cpp    built-in functions (sin, vcross, concat, …)
//   parser_scene.cpp        scene statements and object modifiers
//   parser_materials.cpp    pigment, finish, texture and transform blocks
//   parser_diagnostics.cpp  errors, warnings, notes, "did you mean"
// Construction of description objects (texture rules, transforms) is in
// parser_construction.cpp, apart from the grammar.

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <deque>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "core/error.hpp"
#include "core/function_program.hpp"
#include "geometry/shape.hpp"
#include "scene/lexer.hpp"
#include "scene/parser.hpp"
#include "scene/symbol_table.hpp"
#include "scene/token.hpp"
#include "scene/truetype.hpp"
#include "scene/spline.hpp"
#include "scene/value.hpp"

namespace solidray {

// The chain of include files and macro calls a token was read through, innermost first:
// the notes under a diagnostic.
struct CallContext {
  SourceLoc loc;           // the #include directive or the macro call
  std::string macro_name;  // empty for an include file
  std::shared_ptr<const CallContext> parent;
  bool function = false;  // a call of a user-defined function (macro_name names it), not a macro
};

// The program of x, y, z that `function { pattern { … } }` declares: the pattern's value
// (parser_function_compiler.cpp).
std::shared_ptr<const FunctionProgram> pattern_function(Pigment pattern);

// In a function's body the coordinate names pair up whatever the parameters are called: x is
// u and y is v (POV-Ray 3.7: function(x, y) { u * 10 + v } and function(u, v) { x * 10 + y }
// both give 23 for (2, 3)), and a coordinate name that is no parameter, nor the partner of
// one, is 0 (function(a, b) { x } gives 0). For a parameter list, the parameter `name`
// stands for, or nullopt where it stands for 0; `name` must be one of x, y, z, u, v.
std::optional<std::size_t> coordinate_parameter(const std::vector<std::string>& params, std::string_view name);
bool is_coordinate_name(std::string_view name);

// Object keywords: every POV-Ray 3.7 object kind (shapes and CSG) is built.
bool is_shape_keyword(std::string_view w);
bool is_csg_keyword(std::string_view w);
bool is_object_keyword(std::string_view w);  // a shape, `object` or `light_source`

// A position with the context it was read in, for diagnostics. It holds the file and the
// byte offset, not the line and column: the parser takes a Where at the start of most
// values in case a type error must point there, and looks the line up (loc()) only when a
// diagnostic is made. The file stays alive for the whole parse.
struct Where {
  const TokenSource* file = nullptr;
  TextPos offset = 0;
  std::shared_ptr<const CallContext> context;

  SourceLoc loc() const { return file ? file->loc(offset) : SourceLoc{}; }
};

// A token, the file it came from and its context. The token is a copy (see token.hpp); its
// text views the file, which stays alive for the whole parse.
struct TokenRef {
  Token token;
  const TokenSource* file = nullptr;
  std::shared_ptr<const CallContext> context;

  const Token* operator->() const { return &token; }
  const Token& operator*() const { return token; }
  SourceLoc loc() const { return file->loc(token); }
  Where where() const { return Where{file, token.offset, context}; }
};

class Parser {
 public:
  static constexpr int max_macro_depth = 1000;
  static constexpr int max_include_depth = 100;
  // Nested expressions and object blocks, all together; keeps the evaluator's recursion
  // within the thread's stack.
  static constexpr int max_nesting_depth = 2000;
  // SceneDescription::objects is reserved this far before the parse (see parse()).
  static constexpr std::size_t initial_object_capacity = 4096;

  explicit Parser(const ParseOptions& options);

  // Reads the whole scene. `dir` is the folder relative #include names start from.
  SceneDescription parse(std::shared_ptr<const SourceFile> main_file, std::filesystem::path dir);

 private:
  // ---- input layer (parser_input.cpp) -------------------------------------------------
  enum class BlockKind { if_, while_, for_, switch_ };
  // An open #if/#while/#for/#switch in one frame.
  struct Block {
    Block(BlockKind k, Where l) : kind(k), loc(std::move(l)) {}
    BlockKind kind;
    Where loc;                  // the directive that opened it
    TextPos restart = 0;        // #while: where the #while token starts; #for: its body
    std::string loop_variable;  // #for
    double loop_end = 0, loop_step = 1;
    double switch_value = 0;
    bool switch_running = false;  // a #case matched (or #else reached): its tokens are read
  };
  enum class FrameKind { main, include, macro, function };
  struct Frame {
    FrameKind kind = FrameKind::main;
    const TokenSource* file = nullptr;
    TextPos pos = 0;  // where the frame's next token is lexed from
    std::vector<Block> blocks;
    std::filesystem::path dir;                   // folder of the file, for relative #include names
    std::shared_ptr<const CallContext> context;  // null for the main file
  };
  enum class SkipStop { else_or_end, end_only, case_or_end };

  // The three below are asked for every token, several times: their common case — a
  // lookahead that is an ordinary token (not a directive or macro call left unrun by
  // peek_operator) — is inline, the rest in parser_input.cpp.
  TokenRef next() {  // the next token after directives and macro calls have run
    if (lookahead_ && !lookahead_deferred_) {
      // Moved out, not copied: no reference count of its context taken and dropped.
      TokenRef t = std::move(*lookahead_);
      lookahead_.reset();
      return t;
    }
    return next_fetching();
  }
  // The lookahead, not consumed. The reference is valid until the next call of the input
  // layer: copy the TokenRef to keep it.
  const TokenRef& peek() {
    if (lookahead_ && !lookahead_deferred_) return *lookahead_;
    return peek_fetching();
  }
  // peek() for an operator after an operand (see parser_input.cpp)
  const TokenRef& peek_operator() {
    if (lookahead_) return *lookahead_;
    return peek_operator_fetching();
  }
  TokenRef next_fetching();
  const TokenRef& peek_fetching();
  const TokenRef& peek_operator_fetching();
  TokenRef fetch(bool defer_directives = false);
  // f's token at pos, with f's context in a lexing error; `once`: TokenSource::lex_once.
  // A token the file's cache holds was lexed without error before: returned inline.
  Token lex(const Frame& f, TextPos pos, bool once = false) const {
    if (!once)
      if (const Token* t = f.file->cached(pos)) return *t;
    return lex_uncached(f, pos, once);
  }
  Token lex_uncached(const Frame& f, TextPos pos, bool once) const;
  TokenRef next_raw();            // the next token of the current frame, nothing run
  Token raw_peek() const;         // likewise, not consumed (requires no lookahead)
  bool accept(std::string_view symbol) {
    if (!peek()->is_symbol(symbol)) return false;
    skip();
    return true;
  }
  // Consumes the token next() would return, without returning it.
  void skip() {
    if (lookahead_ && !lookahead_deferred_)
      lookahead_.reset();
    else
      next_fetching();
  }
  // accept() that looks ahead without running a directive or macro call it meets there:
  // that runs when the parser next reads a token (parser_input.cpp).
  bool accept_before_directive(std::string_view symbol);
  // `after` describes what came before, for the message; a "{}" in it stands for `detail`
  // (formatted only when the error happens).
  // (The same as reading next() and testing it: peek() runs what next() would run.)
  void expect(std::string_view symbol, std::string_view after = {}, std::string_view detail = {}) {
    if (peek()->is_symbol(symbol)) return skip();
    error_not_expected(symbol, after, detail);
  }
  [[noreturn]] void error_not_expected(std::string_view symbol, std::string_view after, std::string_view detail);
  bool accept_word(std::string_view word);
  std::string expect_raw_identifier(std::string_view after);
  void push_frame(Frame frame);
  void pop_frame();
  Frame& frame() { return frames_.back(); }
  // Skips raw tokens of the current frame up to the directive that ends the region, at
  // nesting depth 0, and returns it (consumed).
  TokenRef skip_region(SkipStop stop, const Where& opened_at, std::string_view opener);
  void skip_nested_ends(int levels, const Where& opened_at);
  std::shared_ptr<const TokenSource> load(std::shared_ptr<const SourceFile> file);

  // ---- directives (parser_directives.cpp) -----------------------------------------------
  void run_directive(TokenRef directive);
  void directive_declare(TokenRef directive, bool local);
  void directive_undef(TokenRef directive);
  void directive_default(TokenRef directive);
  void directive_include(TokenRef directive);
  void directive_version(TokenRef directive);
  void directive_if(TokenRef directive);
  void directive_ifdef(TokenRef directive, bool want_defined);
  void enter_if(bool condition, const Where& loc, std::string_view opener);
  void directive_else(TokenRef directive);
  void directive_end(TokenRef directive);
  void directive_while(TokenRef directive);
  void directive_for(TokenRef directive);
  void directive_switch(TokenRef directive);
  void directive_case(TokenRef directive, bool range);
  void directive_break(TokenRef directive);
  void directive_macro(TokenRef directive);
  void directive_message(TokenRef directive);
  void directive_fopen(TokenRef directive);
  void directive_read(TokenRef directive);
  void directive_write(TokenRef directive);
  void directive_close(TokenRef directive);  // #fclose
  void call_macro(TokenRef name, const std::shared_ptr<const MacroDef>& macro);
  // After a function's name: its arguments, then its body evaluated with them bound.
  Numeric call_function(TokenRef name, const std::shared_ptr<const FunctionDef>& function);
  // After `function`: a float function's parameters and body, or a placeholder for a kind
  // solidray does not evaluate (pigment, transform, pattern, spline and internal functions).
  Value parse_function_declaration(TokenRef keyword);
  // After `open`, a '{': up to its matching '}', collecting the identifiers met if asked.
  void skip_braced_body(TokenRef open, std::vector<std::string>* identifiers = nullptr);

  // ---- functions compiled for the render (parser_function_compiler.cpp) -----------------
  // What an object or pattern needs that solidray cannot draw yet (an internal function it
  // lacks, in a compiled function; a prism's quadratic spline): the object or pattern is
  // dropped with a warning, `what` followed by what became of it.
  struct NotCompiled {
    Where at;
    std::string what;
  };
  struct FunctionCompilation;
  // A function body's expression with these parameters, read from the current token (the
  // closing '}' is left to the caller).
  std::shared_ptr<const FunctionProgram> compile_function_body(const std::vector<std::string>& params, const Where& at);
  // A declared function's program, compiled at its first use and kept with it.
  std::shared_ptr<const FunctionProgram> compiled(const FunctionDef& def, TokenRef name);
  // `function { … }` after the keyword (a body, or a declared function named alone, which
  // takes x, y, z): the program of x, y, z.
  std::shared_ptr<const FunctionProgram> parse_inline_function(TokenRef keyword);
  std::int32_t compile_ternary(FunctionCompilation& c);
  std::int32_t compile_logical(FunctionCompilation& c);
  std::int32_t compile_relational(FunctionCompilation& c);
  std::int32_t compile_additive(FunctionCompilation& c);
  std::int32_t compile_term(FunctionCompilation& c);
  std::int32_t compile_unary(FunctionCompilation& c);
  std::int32_t compile_primary(FunctionCompilation& c);
  std::vector<std::int32_t> compile_arguments(FunctionCompilation& c, TokenRef name);
  std::int32_t compile_builtin_call(FunctionCompilation& c, TokenRef name);
  std::int32_t compile_user_call(FunctionCompilation& c, TokenRef name, const Shared<FunctionDef>& def);
  // After `spline`: its block. After a spline's name: `(t [, kind])`, the value there.
  Value parse_spline(TokenRef keyword);
  Numeric call_spline(TokenRef name, const Spline& spline);
  double parse_condition(std::string_view directive);
  std::filesystem::path find_include(const std::string& name, const Where& at) const;
  // Whether the scene may read `path`: inside the main scene's folder, a library path, the
  // standard include folder or an --allow-path folder (symbolic links resolved).
  bool may_read(const std::filesystem::path& path) const;
  // Whether the scene may write `path`: inside the main scene's folder or an --allow-path
  // folder (symbolic links resolved), a subset of what it may read.
  bool may_write(const std::filesystem::path& path) const;
  static bool lies_below(const std::filesystem::path& path, const std::vector<std::filesystem::path>& roots);
  void count_loop_iteration(const Where& loop);
  // Where #include would find `name` (a file this parse wrote under that name, else the
  // current file's folder, -L folders, the standard include folder; ".inc" tried when it has
  // no extension); empty when nowhere.
  std::filesystem::path find_file(const std::string& name) const;
  std::vector<std::filesystem::path> include_candidates(const std::string& name) const;

  // ---- expressions (parser_expressions.cpp) ---------------------------------------------
 public:
  Value parse_rvalue();  // the right side of #declare and a macro argument
  Value parse_expression();
  Numeric parse_numeric(std::string_view what, std::string_view detail = {});
  double parse_float(std::string_view what);
  Vec3 parse_vector(std::string_view what);
  ColorFT parse_color(std::string_view what);
  std::string parse_string(std::string_view what);

 private:
  // `at` is always where the current token (peek()) is: the start of what each reads, for
  // its error messages, taken once by the caller rather than at every level.
  Value parse_ternary(const Where& at);
  // The binary operators of `min_level` (binary_level in parser_expressions.cpp) and
  // tighter, by precedence climbing: one loop for & |, the relational operators, + - and * /.
  Value parse_binary(int min_level, const Where& at);
  Value parse_additive();  // + - and tighter: a vector's component, a count before '<'
  Value compare(const TokenRef& op, const Value& left, const Where& loc, const Value& right, const Where& rloc);
  Value parse_unary(const Where& at);  // unary + - ! and the member access of parse_members
  Value parse_members(Value v, const Where& loc);
  Value parse_primary();
  Numeric parse_vector_literal(TokenRef open);
  // Reads a colour; `first` is an already consumed `color`/`rgb`/`red`/… keyword, if any.
  Numeric parse_color_value(std::optional<TokenRef> first);
  Value identifier_value(const TokenRef& name);
  std::optional<Value> builtin_constant(std::string_view name) const;
  // The value as a number (a float for scalar_of), else an error "expected <what> but found
  // a <type>", where a "{}" in `what` stands for `detail`.
  Numeric numeric_of(const Value& v, const Where& loc, std::string_view what, std::string_view detail = {});
  // numeric_of without the copy: the number inside `v`, valid while `v` is.
  const Numeric& number_in(const Value& v, const Where& loc, std::string_view what, std::string_view detail = {});
  double scalar_of(const Value& v, const Where& loc, std::string_view what, std::string_view detail = {});
  bool starts_expression(const TokenRef& t);
  bool starts_color(TokenRef t);

  // ---- built-in functions (parser_functions.cpp) ----------------------------------------
  Value parse_function_call(const TokenRef& name);  // `name` must not be the lookahead
  // The shape of the object argument of trace(), inside(), min_extent() or max_extent(),
  // placed as at the top level; null for an object solidray cannot draw (a placeholder).
  const Shape* geometry_of(const Value& object, const Where& at, std::string_view function);

  // ---- arrays (parser_arrays.cpp) --------------------------------------------------------
  // `array[N]…[M] [{ … }]` after its keyword.
  Value parse_array(TokenRef keyword);
  void parse_array_initialiser(ArrayValue& array, std::size_t dimension, std::size_t& index, const Where& at);
  // Reads `[i]…` (raw: nothing after the last ']' is read) for every dimension of `array`
  // and returns the flat index; `spelling` gets "Name[i][j]".
  std::size_t parse_subscripts(const ArrayValue& array, TokenRef name, std::string& spelling);
  // The identifier token for `Name[i]…` read by the input layer (its subscripts are read).
  TokenRef array_element_token(TokenRef name, const ArrayValue& array);
  // `#declare Name[i]… = value`, the name token read and '[' next.
  void assign_array_element(TokenRef name);
  // `defined(Name[i])` / `#ifdef (Name[i])`: whether `name` is an array whose element is set.
  bool element_defined(TokenRef name);
  // Sets an element, checking that the array keeps one type (POV-Ray's rule).
  void store_element(ArrayValue& array, std::size_t index, Value value, const Where& at,
                     const std::string& spelling = {});

  // ---- scene statements (parser_scene.cpp) ----------------------------------------------
  void parse_statement();
  void parse_camera_body(CameraDesc& camera);
  // mesh_camera { … } after its keyword (parser_mesh_camera.cpp).
  MeshCameraDesc parse_mesh_camera_body();
  void parse_background();
  void parse_sky_sphere(TokenRef keyword);
  void parse_sky_sphere_body(SkySphereDesc& sky);
  // fog { … } as a statement, and the block of a statement or a declaration (parser_fog.cpp)
  void parse_fog(TokenRef keyword);
  void parse_fog_body(FogDesc& fog);
  void parse_rainbow(TokenRef keyword);
  void parse_rainbow_body(RainbowDesc& rainbow);
  // media { … } in an interior or as a statement, and density { … } (parser_media.cpp).
  void parse_media_body(Media& media);
  void parse_density_body(Pigment& density);
  void parse_density_items(Pigment& density, std::string_view closer);
  void parse_density_map(PigmentMap& map);  // after the keyword
  bool density_items_ = false;  // the next parse_pigment_items reads a density's items
  void parse_global_settings();
  void parse_radiosity_body(RadiositySettings& radiosity);  // parser_radiosity.cpp
  void parse_object_radiosity(TokenRef keyword);  // an object's radiosity { importance … }
  void parse_photons_body(PhotonSettings& photons);  // parser_photons.cpp
  void parse_object_photons(ObjectPhotons& photons);  // an object's photons { target … }
  void parse_light_photons(LightDesc& light);  // a light's photons { reflection … }
  // sphere/plane/object/light_source { … } after its keyword (is_object_keyword); nullopt
  // for an object that is left out, already warned about: an isosurface whose function
  // cannot be compiled, a CSG of such objects only, `object { Placeholder }`.
  std::optional<SceneObject> parse_object(TokenRef keyword);
  // `skipped_children`, when given, counts CSG children that were placeholders or lights.
  void parse_object_modifiers(ObjectDesc& object, int* skipped_children = nullptr);
  void parse_shape_parameters(TokenRef keyword, ObjectDesc& object);
  // mesh2 { … } and obj_mesh { "file.obj" … } up to their modifiers (parser_meshes.cpp).
  MeshDesc parse_mesh2_body(TokenRef keyword);
  MeshDesc parse_obj_mesh_body(TokenRef keyword);
  MeshDesc finish_mesh(std::shared_ptr<MeshData> data, const Where& at);
  // sphere_sweep { … } up to its modifiers (parser_shapes.cpp).
  SphereSweepDesc parse_sphere_sweep_parameters();
  // lathe { … } up to its modifiers (parser_shapes.cpp).
  LatheDesc parse_lathe_parameters();
  // polygon { … } up to its modifiers (parser_shapes.cpp).
  PolygonDesc parse_polygon_parameters();
  // prism { … } up to its modifiers (parser_shapes.cpp).
  PrismDesc parse_prism_parameters();
  // text { … } up to its modifiers (parser_text.cpp).
  TextDesc parse_text_parameters();
  // julia_fractal { … } up to its modifiers (parser_julia.cpp).
  JuliaFractalDesc parse_julia_fractal_parameters();
  // blob { … } up to its modifiers (parser_shapes.cpp).
  BlobDesc parse_blob_parameters();
  // isosurface { … } up to its modifiers (parser_function_compiler.cpp).
  IsosurfaceDesc parse_isosurface_parameters();
  ParametricDesc parse_parametric_parameters();
  // contained_by { box { A, B } | sphere { C, R } } (isosurface, parametric): the container.
  void parse_container(bool& sphere, Vec3& box_lo, Vec3& box_hi, Vec3& centre, double& radius);
  // nurbs_patch { … } up to its modifiers (parser_nurbs.cpp).
  NurbsPatchDesc parse_nurbs_patch_body(TokenRef keyword);
  // parse_vector() with a fast path for the long lists of a mesh2 (see parser_meshes.cpp).
  Vec3 parse_mesh_vector(std::string_view what);
  std::optional<Vec3> literal_vector();
  std::optional<ObjectDesc> parse_child_object(TokenRef keyword, const ObjectDesc& parent,
                                               CopyOnWriteVector<LightDesc>* csg_lights);
  // parse_child_object's work on an object already read (or a declared one named bare).
  std::optional<ObjectDesc> attach_child(TokenRef keyword, std::optional<SceneObject> child, const ObjectDesc& parent,
                                         CopyOnWriteVector<LightDesc>* csg_lights);
  // clipped_by { objects } / bounded_by { objects }: the objects go into `into` (null: read and dropped).
  void parse_object_list(TokenRef keyword, ObjectDesc& object, std::vector<ObjectDesc>* into);
  void check_area_light_flags(const LightDesc& light, const Where& at);
  void parse_light_modifiers(LightDesc& light);
  void parse_looks_like(TokenRef keyword, LightDesc& light);
  void parse_projected_through(LightDesc& light);
  std::optional<ObjectDesc> parse_light_object(std::string_view keyword);
  void add_to_scene(SceneObject&& object);  // by reference: an ObjectDesc is ~2 KB to move

  // ---- materials and transforms (parser_materials.cpp) ----------------------------------
  void parse_pigment_body(Pigment& pigment);
  // pigments, patterns and maps (parser_pigments.cpp)
  void parse_pigment_items(Pigment& pigment, std::string_view closer);
  void parse_list_entries(Pigment& pigment);
  // image_map { … } or image_pattern { … } (parser_image_map.cpp); the keyword has been read
  // `extra_item`, when given, sees each item's first token (already read) before the
  // common items and returns whether it took it (bump_map's bump_size and use_index).
  // `textures`: a material_map's block, whose `texture {…}` entries and transformations
  // (composed into `*moved`) come among the image's modifiers.
  ImageMap parse_image_map(std::string_view keyword, const std::function<bool(const TokenRef&)>& extra_item = {},
                           std::vector<Texture>* textures = nullptr, Transform* moved = nullptr);
  // The path of an image file named in the scene, found like an #include file and allowed
  // by the file-access rule; an error at `at` otherwise (parser_image_map.cpp).
  std::filesystem::path resolve_image_file(const std::string& name, const Where& at, std::string_view what);
  // height_field { … } up to its modifiers (parser_height_field.cpp).
  HeightFieldDesc parse_height_field_parameters(TokenRef keyword);
  void parse_turbulence_item(Turbulence& turbulence);
  // density_file's `df3 "file"` (the keyword has been read): reads the grid (parser_density_file.cpp).
  void parse_density_file(Pattern& pattern);
  void parse_warp(Pattern& pattern);  // parser_warps.cpp
  // parser_special_patterns.cpp: slope's block, the object pattern (of colours or pigments,
  // or of textures), the old tiles texture.
  void parse_slope(SlopeParams& slope);
  std::shared_ptr<const Shape> parse_pattern_object();
  void parse_object_pattern(Pigment& pigment);
  void parse_object_texture(Texture& texture);
  void parse_tiles_texture(Texture& texture);
  bool parse_pattern_modifier(Pattern& pattern);
  // A value pattern's keyword (read) and the numbers after it: gradient's axis, spiral1's and spiral2's
  // arms, a fractal's set, constant and iterations, density_file's file. marble, wood, spiral1
  // and spiral2 start with a triangle wave (in pigments, normals and texture maps alike).
  void parse_value_pattern(Pattern& pattern, TokenRef keyword);
  void parse_normal_body(Normal& normal);
  void parse_normal_items(Normal& normal, std::string_view closer);
  // `weights`: an average's map (optional weights, kept in their order, as parse_pigment_map).
  void parse_normal_map(Normal& normal, bool weights = false);
  void parse_slope_map(Normal& normal);
  void parse_color_map(ColorMap& map);
  // `weights`: an average's map, whose values are optional weights kept in their order.
  void parse_pigment_map(PigmentMap& map, bool weights = false);
  void skip_balanced_group();
  void parse_finish_body(Finish& finish);
  void parse_texture_body(Texture& texture);
  void parse_texture_items(Texture& texture, std::string_view closer);
  // texture patterns and texture_map (parser_texture_maps.cpp)
  void parse_texture_pattern(Texture& texture, TokenRef keyword);
  void parse_texture_map(Texture& texture, TokenRef keyword);
  void parse_material_map(Texture& texture, TokenRef keyword);
  void parse_interior_body(Interior& interior);
  void parse_material_body(Material& material);
  void parse_reflection(Finish& finish);
  void parse_irid(Finish& finish);
  void parse_mm_per_unit(SubsurfaceSettings& settings);
  void parse_subsurface_settings(SubsurfaceSettings& settings);
  void parse_finish_subsurface(Finish& finish, TokenRef keyword);
  // A transform keyword's value (translate/rotate/scale/matrix/transform); nullopt when
  // `keyword` is not one. The keyword is already consumed.
  std::optional<Transform> parse_transform_item(TokenRef keyword);
  Transform parse_transform_block();
  void skip_unsupported(TokenRef keyword, std::string_view where);
  void skip_arguments();
  void skip_balanced_block();
  void skip_to_block_end(std::string_view block);
  void skip_extra_textures(Texture& texture);

  // ---- diagnostics (parser_diagnostics.cpp) ---------------------------------------------
 public:
  static std::vector<DiagnosticNote> notes(const std::shared_ptr<const CallContext>& context);
  [[noreturn]] void error(const Where& loc, const std::string& message) const;
  [[noreturn]] void error_expected(std::string_view expected, TokenRef found) const;
  [[noreturn]] void error_undefined(TokenRef name) const;
  // A macro or function (`kind`) named at `call` and defined at `defined` given the wrong
  // number of arguments: the error, with a note at the definition.
  [[noreturn]] void error_argument_count(TokenRef call, std::string_view kind, const std::string& name,
                                         const SourceLoc& defined, std::size_t expected, std::size_t given);
  void warn(const Where& loc, const std::string& message);
  // Warns once per `feature` for the whole parse.
  void warn_once(std::string_view feature, const Where& loc, const std::string& message);
  std::string suggestion(const std::string& name) const;
  // A warning met while an include file declares an identifier is kept with the identifier
  // and given where the scene uses it (issue 5: what the include files declare but solidray
  // cannot draw is warned about only where used).
  struct DeferredWarning {
    std::string feature;  // for warn_once; empty for a plain warning
    Where loc;
    std::string message;
  };
  void use_deferred_warnings(TokenRef name);
  bool warned(std::string_view feature) const { return warned_features_.contains(feature); }
  // `what` with "{}" replaced by `detail`.
  static std::string fill(std::string_view what, std::string_view detail);

 private:
  const ParseOptions& options_;
  SceneDescription scene_;
  // The texture of the last #default (empty before any): what a top-level object without
  // a texture of its own gets when it is added to the scene — POV-Ray's rule, which takes
  // the default in force where the object is used, not where it was declared. Shared, so
  // that a million untextured objects hold one texture.
  CopyOnWrite<Texture> scene_default_texture_;
  int light_groups_ = 0;  // light_group blocks read so far (each takes the next bit)
  // global_settings' number_of_waves so far: ripples and waves patterns take it when they
  // are read (POV-Ray's one global count applies to them all; see parse_global_settings).
  int number_of_waves_ = 10;
  bool wave_pattern_read_ = false;  // a ripples or waves pattern has been read
  // A light_group's end: its lights and objects take the group's bit (parser_scene.cpp).
  void finish_light_group(TokenRef keyword, ObjectDesc& group);
  // A copy of a declared object takes new bits for the light groups it holds.
  void give_light_groups_own_bits(TokenRef at, ObjectDesc& copy);
  SymbolTable symbols_;
  std::vector<Frame> frames_;
  std::optional<TokenRef> lookahead_;
  std::vector<std::shared_ptr<const TokenSource>> files_;  // every file read, kept alive
  // #include files by canonical path (file_cache_key); opening a file for writing drops its entry.
  std::map<std::string, std::shared_ptr<const TokenSource>> file_cache_;
  static std::string file_cache_key(const std::filesystem::path& path);
  // Decoded image maps by canonical path and decoding gamma: each file is read once.
  std::map<std::pair<std::string, double>, std::shared_ptr<const ImageMapPixels>> image_cache_;
  // DF3 grids of density_file patterns, by canonical path: each file is read once.
  std::map<std::string, std::shared_ptr<const DensityGrid>> density_cache_;
  // Fonts read for text objects, by canonical path: each file is read once.
  std::map<std::string, std::shared_ptr<const TrueTypeFont>> font_cache_;
  std::set<std::string, std::less<>> warned_features_;  // transparent: looked up by a token's text
  std::vector<DeferredWarning>* deferring_ = nullptr;  // where warnings go while deferred
  std::unordered_map<std::string, std::vector<DeferredWarning>> deferred_warnings_;  // by identifier
  std::vector<std::uint32_t> rng_streams_;  // seed(): POV-Ray's random streams
  // The text ("Name[i]") of the identifier tokens that stand for array elements: their
  // Token::text views these (a deque never moves its elements when it grows or shrinks at
  // its ends); the oldest are dropped (see parser_arrays.cpp).
  std::deque<std::string> element_tokens_;
  double version_ = 3.7;  // what `version` reads; POV-Ray 3.7's own when never set
  bool version_set_ = false;
  int macro_depth_ = 0;
  // The user-defined functions being evaluated, innermost last: their parameters are found
  // before the built-in x, y, z, u, v and t.
  std::vector<const FunctionDef*> functions_;
  std::uint64_t function_calls_ = 0;  // in all, against ParseOptions::max_iterations
  int include_depth_ = 0;
  std::uint64_t loop_iterations_ = 0;
  std::vector<std::filesystem::path> readable_roots_;  // canonical folders a scene may read below
  std::vector<std::filesystem::path> writable_roots_;  // and write below (a subset)
  std::filesystem::path scene_dir_;  // the main scene's folder: relative #fopen … write names
  std::string scene_file_;           // the main scene's canonical path (file_cache_key)
  int nesting_depth_ = 0;
  // Whether '<' after a float compares (inside parentheses, a directive's condition or a
  // function's arguments) or starts the next value (anywhere else: `14 <-1, -1, -1>` is a
  // count and a vector, as in POV-Ray, where comparisons need parentheses).
  bool less_compares_ = false;
  // The last '<' that did not compare for that reason: an error there says why.
  const TokenSource* declined_less_file_ = nullptr;
  TextPos declined_less_offset_ = 0;
  // #fopen files by identifier (parser_file_io.cpp). A file opened for writing is written
  // through C stdio: its bytes reach the disk at #fclose, or when the parser ends (the end
  // of the scene, or an error: what was written before it stays, as in POV-Ray).
  struct OpenFile {
    std::string name;
    bool reading = false;
    std::shared_ptr<const TokenSource> tokens;  // reading: the file
    TextPos pos = 0;
    struct Close {
      void operator()(std::FILE* f) const { std::fclose(f); }
    };
    std::unique_ptr<std::FILE, Close> out;  // writing: the open file
    std::filesystem::path path;             // writing: where
    Where opened_at;                        // the name at the #fopen
  };
  std::map<std::string, OpenFile> open_files_;
  // Files this parse opened for writing, by the name the scene gave: a later read of that
  // name finds the file written, whichever folder the reading file is in.
  std::map<std::string, std::filesystem::path> written_files_;
  // Where `#fopen … write|append` writes `name` (checked against may_write; an error at `at`).
  std::filesystem::path output_path(const std::string& name, const Where& at) const;
  void open_for_writing(OpenFile& file, bool append, const Where& at);
  // Closes a file open for writing (nothing for one open for reading): an error at `at`
  // when its bytes did not all reach the disk.
  void close_file(OpenFile& file, const Where& at);
  // Pushes the bytes of files open for writing to the disk, so that a read of one of them
  // (before its #fclose) sees what was written.
  void flush_written_files();
  // At the end of the scene: closes the files still open for writing, checking that their
  // bytes reached the disk.
  void close_written_files();
  // The shapes trace(), inside() and the extents asked about last, built once each (a
  // scene traces one object many times in a loop); the object is kept alive so that its
  // address stays its key. Newest last, at most geometry_cache_size.
  struct BuiltGeometry {
    Shared<SceneObject> object;
    std::unique_ptr<Shape> shape;
  };
  static constexpr std::size_t geometry_cache_size = 8;
  std::vector<BuiltGeometry> geometry_cache_;
  // Argument lists of built-in function calls, kept for reuse (parse_function_call).
  struct ArgumentList {
    std::vector<Value> values;
    std::vector<Where> locs;
  };
  std::vector<ArgumentList> spare_argument_lists_;
  int defer_directives_ = 0;  // > 0 while a #declare reads its value (see peek_operator)
  bool fetch_deferred_ = false;      // fetch() returned a directive or macro call unrun
  bool lookahead_deferred_ = false;  // the lookahead is such a token

  // Sets less_compares_ for as long as it lives.
  class LessCompares {
   public:
    LessCompares(Parser& parser, bool compares) : parser_(parser), saved_(parser.less_compares_) {
      parser.less_compares_ = compares;
    }
    ~LessCompares() { parser_.less_compares_ = saved_; }
    LessCompares(const LessCompares&) = delete;
    LessCompares& operator=(const LessCompares&) = delete;

   private:
    Parser& parser_;
    bool saved_;
  };

  // Counts one level of nesting for as long as it lives.
  class NestingGuard {
   public:
    NestingGuard(Parser& parser, const Where& where);
    ~NestingGuard() { --parser_.nesting_depth_; }
    NestingGuard(const NestingGuard&) = delete;
    NestingGuard& operator=(const NestingGuard&) = delete;

   private:
    Parser& parser_;
  };
};

}  // namespace solidray
