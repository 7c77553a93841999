// A minimal check that always runs, whatever NDEBUG says, and a test registry.
#ifndef MESH_DENOISING_TEST_CHECK_H
#define MESH_DENOISING_TEST_CHECK_H

#include <cstdlib>
#include <functional>
#include <iostream>
#include <string>
#include <vector>

namespace test {

inline int& failures()
{
  static int n = 0;
  return n;
}

#define CHECK(cond)                                                                       \
  do {                                                                                    \
    if(!(cond)) {                                                                         \
      ++::test::failures();                                                               \
      std::cerr << __FILE__ << ":" << __LINE__ << ": CHECK failed: " #cond << std::endl;  \
    }                                                                                     \
  } while(false)

#define CHECK_THROWS(expr, Exception)                                                     \
  do {                                                                                    \
    bool thrown_ = false;                                                                 \
    try { expr; } catch(const Exception&) { thrown_ = true; }                             \
    if(!thrown_) {                                                                        \
      ++::test::failures();                                                               \
      std::cerr << __FILE__ << ":" << __LINE__ << ": no " #Exception " from " #expr << std::endl; \
    }                                                                                     \
  } while(false)

// Exit code that CTest reports as "skipped" (SKIP_RETURN_CODE).
constexpr int skipped = 77;

struct Case
{
  std::string name;
  std::function<int()> run; // returns 0, or `skipped`
};

inline std::vector<Case>& cases()
{
  static std::vector<Case> c;
  return c;
}

struct Register
{
  Register(const char* name, std::function<int()> f) { cases().push_back({name, std::move(f)}); }
};

// Runs the case named argv[1], or all cases. Returns `skipped` if every case run was skipped.
inline int main(int argc, char** argv)
{
  int ran = 0, skips = 0;
  for(const Case& c : cases())
  {
    if(argc > 1 && c.name != argv[1])
      continue;
    const int before = failures();
    std::cout << "[ RUN  ] " << c.name << std::endl;
    const int r = c.run();
    ++ran;
    if(r == skipped)
    {
      ++skips;
      std::cout << "[ SKIP ] " << c.name << std::endl;
    }
    else
      std::cout << (failures() == before ? "[  OK  ] " : "[ FAIL ] ") << c.name << std::endl;
  }
  if(ran == 0)
  {
    std::cerr << "no test case named " << (argc > 1 ? argv[1] : "") << std::endl;
    return 1;
  }
  if(failures() > 0)
    return 1;
  return skips == ran ? skipped : 0;
}

} // namespace test

#define TEST_CASE(name)                                                  \
  static int name();                                                     \
  static ::test::Register register_##name(#name, name);                  \
  static int name()

#endif // MESH_DENOISING_TEST_CHECK_H
