// A plugin library that needs a symbol nothing defines: loading it must fail
// with the loader's message (the loader binds every symbol at load).
extern "C" double sphTestSymbolDefinedNowhere();

namespace {
const double value = sphTestSymbolDefinedNowhere();
}  // namespace
