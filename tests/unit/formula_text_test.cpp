// The tooltips' formulas: ASCII notation to Greek letters, subscripts and superscripts, and the fonts
// that hold those glyphs at every UI scale.
#include <gtest/gtest.h>
#include <imgui.h>

#include "ui/formula_text.h"
#include "ui/shown_text.h"
#include "ui/ui_fonts.h"

namespace sp {
namespace {

using R = FormulaRun;

TEST(FormulaText, GreekLettersSubscriptsAndTheDot) {
    auto lines = formulaLines("alpha_d (n . u_l)+ C_l C_o");
    ASSERT_EQ(lines.size(), 1u);
    std::vector<R> want = {{"\u03b1", R::Normal}, {"d", R::Sub}, {" (n \u00b7 u", R::Normal}, {"l", R::Sub},
                           {")+ C", R::Normal},   {"l", R::Sub}, {" C", R::Normal},          {"o", R::Sub}};
    EXPECT_EQ(lines[0], want);
}

TEST(FormulaText, SuperscriptsAfterAValueOrAParenthesis) {
    auto l = formulaLines("(u_r . u_v)+^s_exp and 256^2 and x^{2 lambda}")[0];
    std::vector<R> want = {{"(u", R::Normal}, {"r", R::Sub},   {" \u00b7 u", R::Normal}, {"v", R::Sub},
                           {")+", R::Normal}, {"s_exp", R::Sup}, {" and 256", R::Normal}, {"2", R::Sup},
                           {" and x", R::Normal}, {"2 \u03bb", R::Sup}};
    EXPECT_EQ(l, want);
}

TEST(FormulaText, KeyNamesAndOrdinaryWordsStayAsTheyAre) {
    // toon_levels: the base is not one letter; alphabet, pixel: not whole Greek names; a lone " ^ " is text.
    auto l = formulaLines("toon_levels, shading.toon_target, alphabet pi_x2 uv_grid a ^ b")[0];
    std::vector<R> want = {{"toon_levels, shading.toon_target, alphabet \u03c0", R::Normal}, {"x2", R::Sub},
                           {" uv_grid a ^ b", R::Normal}};
    EXPECT_EQ(l, want);
    EXPECT_EQ(formulaLines("a\nb").size(), 2u);
}

// Issue #24: --probe's JSON writes its formulas in the tooltips' notation, as plain UTF-8.
TEST(FormulaText, NotationTextIsTheTooltipsNotationInUnicode) {
    EXPECT_EQ(notationText("alpha_d (n . u_l)+ C_l C_o = 0.7 x 0.5"), "α_d (n · uₗ)₊ Cₗ Cₒ = 0.7 × 0.5");
    EXPECT_EQ(notationText("alpha_s (u_r . u_v)+^s C_l"), "αₛ (uᵣ · uᵥ)₊ˢ Cₗ");
    EXPECT_EQ(notationText("0.988^64 and p_1, A_3"), "0.988⁶⁴ and p₁, A₃");
    // What has no Unicode script letter keeps TeX's mark; key names and ordinary words stay.
    EXPECT_EQ(notationText("toon_levels = 4, x_ndc"), "toon_levels = 4, x_ndc");
    EXPECT_EQ(notationText("a + b, (x)+y"), "a + b, (x)+y");
}

TEST(FormulaText, ALongHostileLineIsLinear) {
    std::string text(200000, '_');
    for (size_t i = 0; i < text.size(); i += 3) text[i] = 'a';
    text += std::string(100000, '^');
    auto lines = formulaLines(text);
    ASSERT_EQ(lines.size(), 1u);
}

TEST(FormulaText, TheFontsHoldTheGlyphsAtEveryScale) {
    ImGui::CreateContext();
    for (float scale : {1.0f, 2.0f}) {
        ASSERT_TRUE(buildUiFonts(scale)) << "DejaVu Sans is missing (fonts-dejavu-core)";
        ImGuiIO& io = ImGui::GetIO();
        unsigned char* pixels = nullptr;
        int w = 0, h = 0;
        io.Fonts->GetTexDataAsRGBA32(&pixels, &w, &h);
        ImFont* font = io.Fonts->Fonts[0];
        for (ImWchar c : {ImWchar(0x03b1), ImWchar(0x03bb), ImWchar(0x00b7), ImWchar(0x2211), ImWchar(0x00b2)})
            EXPECT_NE(font->FindGlyphNoFallback(c), nullptr) << "scale " << scale << ": no glyph U+" << std::hex << int(c);
        EXPECT_NE(font->FindGlyphNoFallback('A'), nullptr);
        if (scale == 1.0f) EXPECT_EQ(font->FontSize, 13.0f) << "scale 1 keeps ImGui's own 13-pixel font";
        else EXPECT_EQ(font->FontSize, 28.0f);
    }
    ImGui::DestroyContext();
}

// User text is cut before ImGui draws it: at a code point, never inside one, with what was left out.
TEST(ShownText, CutsAtACodePointAndSaysHowMuchIsLeft) {
    EXPECT_EQ(shownText("short"), "short");
    EXPECT_EQ(shownText(std::string(4000, 'a')), std::string(4000, 'a'));
    EXPECT_EQ(shownText(std::string(4001, 'a')), std::string(4000, 'a') + "... (1 more characters not shown)");
    // Three 2-byte letters, cut after two: the bytes of the third are not split.
    EXPECT_EQ(shownText("\xc3\xa9\xc3\xa9\xc3\xa9", 2), "\xc3\xa9\xc3\xa9... (1 more characters not shown)");
    EXPECT_EQ(shownText(std::string(100000, 'x')).size(), 4000u + std::string("... (96000 more characters not shown)").size());
}

}  // namespace
}  // namespace sp
