// as in OpenArena's scripts/common.shader
textures/common/clip
{
	surfaceparm nolightmap
	surfaceparm nodraw /* block */ surfaceparm nonsolid
	surfaceparm playerclip
}
textures/sfx/beam { surfaceparm trans { map "textures/sfx/beam.tga" blendFunc add } }
textures/skies/x { surfaceparm sky skyparms env/x - - }
textures/grate { { map g.tga alphaFunc GE128 } { map $lightmap blendfunc GL_DST_COLOR GL_ZERO } }
