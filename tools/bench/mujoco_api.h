// MuJoCo's functions for the benchmarks that measure it beside us: libmujoco (Debian's libmujoco-dev) is opened at
// run time, so that the benchmarks build without linking it and skip where it is not installed. Include only where
// <mujoco/mujoco.h> exists.
#pragma once

#include <dlfcn.h>
#include <mujoco/mujoco.h>

#include <type_traits>

namespace bench {

/// The MuJoCo functions the benchmarks call.
struct MujocoApi {
  decltype(&mj_loadXML) loadXML;
  decltype(&mj_makeData) makeData;
  decltype(&mj_kinematics) kinematics;
  decltype(&mjv_defaultScene) defaultScene;
  decltype(&mjv_defaultCamera) defaultCamera;
  decltype(&mjv_defaultOption) defaultOption;
  decltype(&mjr_defaultContext) defaultContext;
  decltype(&mjv_makeScene) makeScene;
  decltype(&mjr_makeContext) makeContext;
  decltype(&mjr_setBuffer) setBuffer;
  decltype(&mjv_updateScene) updateScene;
  decltype(&mjr_render) renderScene;
  decltype(&mjr_readPixels) readPixels;
  decltype(&mj_step) step;
  decltype(&mj_forward) forward;

  // The library's functions, or nullptr when libmujoco is not installed.
  static const MujocoApi* get() {
    static const MujocoApi* api = [] () -> const MujocoApi* {
      void* lib = dlopen("libmujoco.so.2.2.2", RTLD_NOW | RTLD_LOCAL);
      if (!lib) lib = dlopen("libmujoco.so", RTLD_NOW | RTLD_LOCAL);
      if (!lib) return nullptr;
      auto* a = new MujocoApi;
      bool ok = true;
      auto load = [&](auto& f, const char* name) {
        f = reinterpret_cast<std::remove_reference_t<decltype(f)>>(dlsym(lib, name));
        ok &= f != nullptr;
      };
      load(a->loadXML, "mj_loadXML");
      load(a->makeData, "mj_makeData");
      load(a->kinematics, "mj_kinematics");
      load(a->defaultScene, "mjv_defaultScene");
      load(a->defaultCamera, "mjv_defaultCamera");
      load(a->defaultOption, "mjv_defaultOption");
      load(a->defaultContext, "mjr_defaultContext");
      load(a->makeScene, "mjv_makeScene");
      load(a->makeContext, "mjr_makeContext");
      load(a->setBuffer, "mjr_setBuffer");
      load(a->updateScene, "mjv_updateScene");
      load(a->renderScene, "mjr_render");
      load(a->readPixels, "mjr_readPixels");
      load(a->step, "mj_step");
      load(a->forward, "mj_forward");
      return ok ? a : nullptr;
    }();
    return api;
  }
};

}  // namespace bench
