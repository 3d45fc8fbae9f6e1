// The scene memory budget's arithmetic (render/scene_memory.h): a key counted once, the refusal
// naming what is needed, what is taken and the budget, and the sizes a texture is counted at.
#include <gtest/gtest.h>

#include "render/scene_memory.h"

using namespace sp;

TEST(SceneMemory, EachKeyIsCountedOnceAndARefusalNamesTheBudget) {
    SceneMemory m(size_t(10) << 20);
    EXPECT_EQ(m.charge("a", size_t(6) << 20), "");
    EXPECT_EQ(m.charge("a", size_t(6) << 20), "");  // shared by another object: counted once
    EXPECT_EQ(m.used(), size_t(6) << 20);
    EXPECT_EQ(m.charge("b", size_t(5) << 20),
              "needs 5.0 MiB, and the scene's textures and meshes before it take 6.0 MiB of the scene memory "
              "budget of 10.0 MiB (--scene-memory-limit SIZE raises it)");
    EXPECT_EQ(m.used(), size_t(6) << 20);  // a refused key is not counted
    EXPECT_EQ(m.charge("c", size_t(4) << 20), "");  // exactly the budget fits
    EXPECT_EQ(m.charge("huge", size_t(3) << 30),
              "needs 3 GiB, more than all of the scene memory budget of 10.0 MiB (--scene-memory-limit SIZE raises it)");
    m.begin();  // the next scene starts from nothing
    EXPECT_EQ(m.used(), 0u);
    EXPECT_EQ(m.charge("b", size_t(5) << 20), "");
}

TEST(SceneMemory, ATextureIsCountedWithItsWholeChain) {
    EXPECT_EQ(textureBytes(4, 4, 4, false), 64u);
    EXPECT_EQ(textureBytes(4, 4, 4, true), (16u + 4u + 1u) * 4u);
    EXPECT_EQ(textureBytes(8, 2, 4, true), (16u + 4u + 2u + 1u) * 4u);  // 8x2, 4x1, 2x1, 1x1
    EXPECT_EQ(textureBytes(8192, 8192, 4, true), 357913940u);          // 341.3 MiB
    EXPECT_EQ(describeBytes(357913940u), "341.3 MiB");
}
