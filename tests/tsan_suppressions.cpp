// ThreadSanitizer's suppressions for the tsan preset, compiled into every test binary when XS_TSAN is on (so
// ctest and a test binary run by hand both use them). There is one kind, for one library.
//
// called_from_lib:libOpenImageIO*: OpenImageIO (Debian's, not built with TSan) decodes some files on its own
// thread pool (libOpenImageIO_Util), synchronised by code TSan cannot see. The only accesses TSan sees from
// it are its calls to intercepted functions (memmove, operator new, ...), and it reports those as races
// between OpenImageIO's threads (first seen: DdsFile.OpenImageIoReadsItWithinOneCodeOfOurDecode, a memmove
// on the main thread against an operator new on OIIO's worker). `called_from_lib` makes TSan ignore exactly
// the intercepted calls made from inside those libraries; every access of the project's own (instrumented)
// code is still checked, so no race of ours can hide behind it. TBB needs nothing here: core/parallel_for.h
// annotates it instead (a `race:libtbb` pattern would match every worker stack and hide real races).
extern "C" const char* __tsan_default_suppressions() {
  return "called_from_lib:libOpenImageIO_Util.so\n"
         "called_from_lib:libOpenImageIO.so\n";
}
