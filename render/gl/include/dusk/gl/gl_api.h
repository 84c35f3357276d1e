// The OpenGL 4.5 core functions dusk uses, loaded from the current context's GetProcAddress
// (OSMesa or EGL). There is no global GL state in dusk: a GlContext owns its table.
#pragma once

#include <GL/glcorearb.h>

namespace dusk::gl {

#define DUSK_GL_FUNCTIONS(X)                                                                        \
  X(PFNGLGETSTRINGPROC, GetString)                                                                  \
  X(PFNGLGETINTEGERVPROC, GetIntegerv)                                                              \
  X(PFNGLGETERRORPROC, GetError)                                                                    \
  X(PFNGLFINISHPROC, Finish)                                                                        \
  X(PFNGLCREATEQUERIESPROC, CreateQueries)                                                          \
  X(PFNGLDELETEQUERIESPROC, DeleteQueries)                                                          \
  X(PFNGLQUERYCOUNTERPROC, QueryCounter)                                                            \
  X(PFNGLGETQUERYOBJECTUI64VPROC, GetQueryObjectui64v)                                              \
  X(PFNGLVIEWPORTPROC, Viewport)                                                                    \
  X(PFNGLENABLEPROC, Enable)                                                                        \
  X(PFNGLDISABLEPROC, Disable)                                                                      \
  X(PFNGLCLEARCOLORPROC, ClearColor)                                                                \
  X(PFNGLCLEARPROC, Clear)                                                                          \
  X(PFNGLREADPIXELSPROC, ReadPixels)                                                                \
  X(PFNGLPIXELSTOREIPROC, PixelStorei)                                                              \
  X(PFNGLCREATEFRAMEBUFFERSPROC, CreateFramebuffers)                                                \
  X(PFNGLDELETEFRAMEBUFFERSPROC, DeleteFramebuffers)                                                \
  X(PFNGLBINDFRAMEBUFFERPROC, BindFramebuffer)                                                      \
  X(PFNGLNAMEDFRAMEBUFFERTEXTUREPROC, NamedFramebufferTexture)                                      \
  X(PFNGLNAMEDFRAMEBUFFERDRAWBUFFERSPROC, NamedFramebufferDrawBuffers)                              \
  X(PFNGLCHECKNAMEDFRAMEBUFFERSTATUSPROC, CheckNamedFramebufferStatus)                              \
  X(PFNGLCREATETEXTURESPROC, CreateTextures)                                                        \
  X(PFNGLDELETETEXTURESPROC, DeleteTextures)                                                        \
  X(PFNGLTEXTURESTORAGE2DPROC, TextureStorage2D)                                                    \
  X(PFNGLGETTEXTUREIMAGEPROC, GetTextureImage)                                                      \
  X(PFNGLCREATESHADERPROC, CreateShader)                                                            \
  X(PFNGLDELETESHADERPROC, DeleteShader)                                                            \
  X(PFNGLSHADERSOURCEPROC, ShaderSource)                                                            \
  X(PFNGLCOMPILESHADERPROC, CompileShader)                                                          \
  X(PFNGLGETSHADERIVPROC, GetShaderiv)                                                              \
  X(PFNGLGETSHADERINFOLOGPROC, GetShaderInfoLog)                                                    \
  X(PFNGLCREATEPROGRAMPROC, CreateProgram)                                                          \
  X(PFNGLDELETEPROGRAMPROC, DeleteProgram)                                                          \
  X(PFNGLATTACHSHADERPROC, AttachShader)                                                            \
  X(PFNGLLINKPROGRAMPROC, LinkProgram)                                                              \
  X(PFNGLGETPROGRAMIVPROC, GetProgramiv)                                                            \
  X(PFNGLGETPROGRAMINFOLOGPROC, GetProgramInfoLog)                                                  \
  X(PFNGLUSEPROGRAMPROC, UseProgram)                                                                \
  X(PFNGLGETUNIFORMLOCATIONPROC, GetUniformLocation)                                                \
  X(PFNGLPROGRAMUNIFORM4FPROC, ProgramUniform4f)                                                    \
  X(PFNGLCREATEVERTEXARRAYSPROC, CreateVertexArrays)                                                \
  X(PFNGLDELETEVERTEXARRAYSPROC, DeleteVertexArrays)                                                \
  X(PFNGLBINDVERTEXARRAYPROC, BindVertexArray)                                                      \
  X(PFNGLDRAWARRAYSPROC, DrawArrays)                                                                \
  X(PFNGLDISPATCHCOMPUTEPROC, DispatchCompute)                                                      \
  X(PFNGLBINDIMAGETEXTUREPROC, BindImageTexture)                                                    \
  X(PFNGLMEMORYBARRIERPROC, MemoryBarrier)                                                          \
  X(PFNGLDRAWELEMENTSPROC, DrawElements)                                                            \
  X(PFNGLDRAWARRAYSINSTANCEDPROC, DrawArraysInstanced)                                              \
  X(PFNGLDRAWELEMENTSINSTANCEDPROC, DrawElementsInstanced)                                          \
  X(PFNGLBLENDFUNCPROC, BlendFunc)                                                                  \
  X(PFNGLFRONTFACEPROC, FrontFace)                                                                  \
  X(PFNGLCOPYIMAGESUBDATAPROC, CopyImageSubData)                                                    \
  X(PFNGLDEPTHFUNCPROC, DepthFunc)                                                                  \
  X(PFNGLDEPTHMASKPROC, DepthMask)                                                                  \
  X(PFNGLCREATEBUFFERSPROC, CreateBuffers)                                                          \
  X(PFNGLDELETEBUFFERSPROC, DeleteBuffers)                                                          \
  X(PFNGLNAMEDBUFFERDATAPROC, NamedBufferData)                                                      \
  X(PFNGLVERTEXARRAYVERTEXBUFFERPROC, VertexArrayVertexBuffer)                                      \
  X(PFNGLVERTEXARRAYELEMENTBUFFERPROC, VertexArrayElementBuffer)                                    \
  X(PFNGLVERTEXARRAYATTRIBFORMATPROC, VertexArrayAttribFormat)                                      \
  X(PFNGLVERTEXARRAYATTRIBBINDINGPROC, VertexArrayAttribBinding)                                    \
  X(PFNGLENABLEVERTEXARRAYATTRIBPROC, EnableVertexArrayAttrib)                                      \
  X(PFNGLVERTEXARRAYBINDINGDIVISORPROC, VertexArrayBindingDivisor)                                  \
  X(PFNGLPROGRAMUNIFORMMATRIX3FVPROC, ProgramUniformMatrix3fv)                                      \
  X(PFNGLPROGRAMUNIFORM4FVPROC, ProgramUniform4fv)                                                  \
  X(PFNGLTEXTURESTORAGE3DPROC, TextureStorage3D)                                                    \
  X(PFNGLTEXTURESUBIMAGE2DPROC, TextureSubImage2D)                                                  \
  X(PFNGLTEXTURESUBIMAGE3DPROC, TextureSubImage3D)                                                  \
  X(PFNGLTEXTUREPARAMETERIPROC, TextureParameteri)                                                  \
  X(PFNGLGENERATETEXTUREMIPMAPPROC, GenerateTextureMipmap)                                          \
  X(PFNGLBINDTEXTUREUNITPROC, BindTextureUnit)                                                      \
  X(PFNGLPROGRAMUNIFORM1IPROC, ProgramUniform1i)                                                    \
  X(PFNGLPROGRAMUNIFORM1FPROC, ProgramUniform1f)                                                    \
  X(PFNGLPROGRAMUNIFORM2FPROC, ProgramUniform2f)                                                    \
  X(PFNGLPROGRAMUNIFORM2IPROC, ProgramUniform2i)                                                    \
  X(PFNGLPROGRAMUNIFORM3FPROC, ProgramUniform3f)                                                    \
  X(PFNGLPROGRAMUNIFORMMATRIX4FVPROC, ProgramUniformMatrix4fv)

struct GlApi {
#define DUSK_GL_MEMBER(type, name) type name = nullptr;
  DUSK_GL_FUNCTIONS(DUSK_GL_MEMBER)
#undef DUSK_GL_MEMBER
};

}  // namespace dusk::gl
