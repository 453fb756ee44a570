// Object wrapper of osgCamCtl::GpuResidentStereo, StereoRig's GPU-resident technique: its
// user parameters (textured eyes, parameter read-back). A rig writes the same two values
// as its own GpuTextured and ReadBackParameters properties, so older .osgt files without
// a technique object keep loading; this wrapper serves the technique as an object of its
// own (osgDB::writeObjectFile, readObjectFile).
#include <osgCamCtl/GpuResidentStereo.h>
#include <osgDB/ObjectWrapper>

REGISTER_OBJECT_WRAPPER(osgCamCtl_GpuResidentStereo, new osgCamCtl::GpuResidentStereo,
                        osgCamCtl::GpuResidentStereo, "osg::Object osgCamCtl::GpuResidentStereo") {
  ADD_BOOL_SERIALIZER(Textured, false);
  ADD_BOOL_SERIALIZER(ReadBackParameters, false);
}
