// No include guard: the end of the region fp_push.hpp opened (see there).
#if defined(__clang__) && SBRDF_BIT_GUARDS
#pragma float_control(pop)
#endif
