// Interrupt requests (ktc/interrupt.hpp) and MD that knows when it has failed (ktc/md_state.hpp).
#include <catch2/catch.hpp>

#include <ktc/interrupt.hpp>

TEST_CASE("an interrupt request is seen, thrown once asked, and cleared", "[interrupt]") {
  ktc::clear_interrupt();
  CHECK_FALSE(ktc::interrupt_requested());
  CHECK_NOTHROW(ktc::throw_if_interrupted());
  ktc::request_interrupt(15);
  CHECK(ktc::interrupt_requested());
  try {
    ktc::throw_if_interrupted();
    FAIL("no exception");
  } catch (const ktc::Interrupted& e) {
    CHECK(e.signal() == 15);
  }
  ktc::clear_interrupt();
  CHECK_FALSE(ktc::interrupt_requested());
}
