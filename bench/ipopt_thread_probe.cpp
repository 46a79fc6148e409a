// Probe (not a test): calls Ipopt 3.11 from two threads at once WITHOUT the
// core's mutex and compares with sequential results. On Debian 12's
// coinor-libipopt (MUMPS sequential) it crashes with SIGSEGV (docs/efficiency.md).
// Build: cmake --build build --target ipopt_thread_probe; run build/ipopt_thread_probe
// Experiment: Ipopt 3.11 + Debian MUMPS from two threads at once, no mutex.
#include <IpIpoptApplication.hpp>
#include <IpTNLP.hpp>
#include <thread>
#include <vector>
#include <cstdio>
#include <cmath>
using namespace Ipopt;
// min sum (x_i - c_i)^2 s.t. sum x = 1, x >= 0 ; n = 8
class Q : public TNLP { public:
  double c[8]; double sol[8]; int st=-1;
  Q(double s){ for(int i=0;i<8;i++) c[i]=std::sin(s*(i+1)); }
  bool get_nlp_info(Index& n, Index& m, Index& nj, Index& nh, IndexStyleEnum& s) override { n=8;m=1;nj=8;nh=8;s=C_STYLE;return true;}
  bool get_bounds_info(Index n, Number* xl, Number* xu, Index, Number* gl, Number* gu) override { for(int i=0;i<n;i++){xl[i]=0;xu[i]=1e20;} gl[0]=gu[0]=1; return true;}
  bool get_starting_point(Index n, bool, Number* x, bool, Number*, Number*, Index, bool, Number*) override { for(int i=0;i<n;i++) x[i]=0.1; return true;}
  bool eval_f(Index n, const Number* x, bool, Number& f) override { f=0; for(int i=0;i<n;i++) f+=(x[i]-c[i])*(x[i]-c[i]); return true;}
  bool eval_grad_f(Index n, const Number* x, bool, Number* g) override { for(int i=0;i<n;i++) g[i]=2*(x[i]-c[i]); return true;}
  bool eval_g(Index n, const Number* x, bool, Index, Number* g) override { g[0]=0; for(int i=0;i<n;i++) g[0]+=x[i]; return true;}
  bool eval_jac_g(Index n, const Number*, bool, Index, Index, Index* r, Index* cc, Number* v) override { for(int i=0;i<n;i++){ if(!v){r[i]=0;cc[i]=i;} else v[i]=1;} return true;}
  bool eval_h(Index n, const Number*, bool, Number of, Index, const Number*, bool, Index, Index* r, Index* cc, Number* v) override { for(int i=0;i<n;i++){ if(!v){r[i]=cc[i]=i;} else v[i]=2*of;} return true;}
  void finalize_solution(SolverReturn s, Index n, const Number* x, const Number*, const Number*, Index, const Number*, const Number*, Number, const IpoptData*, IpoptCalculatedQuantities*) override { st=s; for(int i=0;i<n;i++) sol[i]=x[i]; }
};
void solve(double s, double* out, int* st){ SmartPtr<Q> q=new Q(s); SmartPtr<IpoptApplication> app=IpoptApplicationFactory(); app->Options()->SetIntegerValue("print_level",0); app->Options()->SetStringValue("sb","yes"); app->Options()->SetNumericValue("tol",1e-10); app->Initialize(); app->OptimizeTNLP(GetRawPtr(q)); for(int i=0;i<8;i++) out[i]=q->sol[i]; *st=q->st; }
int main(){ const int N=3000; std::vector<double> a(N*8), b(N*8); std::vector<int> sa(N), sb(N);
  for(int k=0;k<N;k++) solve(0.01*k, &a[k*8], &sa[k]);
  auto w=[&](int s0){ for(int k=s0;k<N;k+=2) solve(0.01*k,&b[k*8],&sb[k]); };
  std::thread t1(w,0), t2(w,1); t1.join(); t2.join();
  int bad=0; double md=0; for(int k=0;k<N;k++){ if(sa[k]!=sb[k]) bad++; for(int i=0;i<8;i++) md=std::max(md,std::fabs(a[k*8+i]-b[k*8+i])); }
  printf("solves %d, status mismatches %d, max |diff| %.3g\n", N, bad, md); }
