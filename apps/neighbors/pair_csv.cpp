#include "pair_csv.hpp"

#include <hullpoint/io/atomic_file.hpp>

#include <algorithm>
#include <charconv>
#include <vector>

namespace hullpoint::apps {

void write_pair_csv(const std::string& file, const NeighborList<Kokkos::HostSpace>& neighbors) {
  io::write_file_atomically(file, [&](std::ostream& out) {
    out << "i,j\n";
    std::vector<int> row;
    std::string buffer;
    char number[16];
    for (int i = 0; i < neighbors.size(); ++i) {
      row.assign(neighbors.indices.data() + neighbors.offsets(i), neighbors.indices.data() + neighbors.offsets(i + 1));
      std::sort(row.begin(), row.end());  // the kernels sort rows already; the file format promises it
      for (int j : row) {
        buffer.append(number, std::to_chars(number, number + sizeof number, i).ptr);
        buffer.push_back(',');
        buffer.append(number, std::to_chars(number, number + sizeof number, j).ptr);
        buffer.push_back('\n');
      }
      if (buffer.size() > (1u << 16)) {
        out << buffer;
        buffer.clear();
      }
    }
    out << buffer;
  });
}

}  // namespace hullpoint::apps
