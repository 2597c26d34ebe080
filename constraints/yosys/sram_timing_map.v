// erp estimate's timing view of a memory: each $mem_v2 cell becomes one timing cell of
// constraints/sram_timing.lib per pin bit, so OpenSTA times the paths into and out of it.
// Written after `stat` has costed the memory and before the timing netlist; the cells have
// no area and no function worth simulating.
(* techmap_celltype = "$mem_v2" *)
module _erp_sram_timing (RD_CLK, RD_EN, RD_ARST, RD_SRST, RD_ADDR, RD_DATA, WR_CLK, WR_EN,
                         WR_ADDR, WR_DATA);
  parameter MEMID = "";
  parameter signed SIZE = 4;
  parameter signed OFFSET = 0;
  parameter signed ABITS = 2;
  parameter signed WIDTH = 8;
  parameter signed INIT = 1'bx;
  parameter signed RD_PORTS = 1;
  parameter RD_CLK_ENABLE = 1'b1;
  parameter RD_CLK_POLARITY = 1'b1;
  parameter RD_TRANSPARENCY_MASK = 1'b0;
  parameter RD_COLLISION_X_MASK = 1'b0;
  parameter RD_WIDE_CONTINUATION = 1'b0;
  parameter RD_CE_OVER_SRST = 1'b0;
  parameter RD_ARST_VALUE = 1'b0;
  parameter RD_SRST_VALUE = 1'b0;
  parameter RD_INIT_VALUE = 1'b0;
  parameter signed WR_PORTS = 1;
  parameter WR_CLK_ENABLE = 1'b1;
  parameter WR_CLK_POLARITY = 1'b1;
  parameter WR_PRIORITY_MASK = 1'b0;
  parameter WR_WIDE_CONTINUATION = 1'b0;

  input [RD_PORTS-1:0] RD_CLK;
  input [RD_PORTS-1:0] RD_EN;
  input [RD_PORTS-1:0] RD_ARST;
  input [RD_PORTS-1:0] RD_SRST;
  input [RD_PORTS*ABITS-1:0] RD_ADDR;
  output [RD_PORTS*WIDTH-1:0] RD_DATA;
  input [WR_PORTS-1:0] WR_CLK;
  input [WR_PORTS*WIDTH-1:0] WR_EN;
  input [WR_PORTS*ABITS-1:0] WR_ADDR;
  input [WR_PORTS*WIDTH-1:0] WR_DATA;

  genvar p, b;
  // Writes: address, enables and data sampled at the write clock.
  for (p = 0; p < WR_PORTS; p = p + 1) begin : write_port
    for (b = 0; b < ABITS; b = b + 1) begin : address
      ERP_SRAM_IN pin (.CLK(WR_CLK[p]), .D(WR_ADDR[p*ABITS+b]));
    end
    for (b = 0; b < WIDTH; b = b + 1) begin : data
      ERP_SRAM_IN enable (.CLK(WR_CLK[p]), .D(WR_EN[p*WIDTH+b]));
      ERP_SRAM_IN pin (.CLK(WR_CLK[p]), .D(WR_DATA[p*WIDTH+b]));
    end
  end
  for (p = 0; p < RD_PORTS; p = p + 1) begin : read_port
    if (RD_CLK_ENABLE[p]) begin : synchronous
      // Address and enable sampled at the read clock, the data an access time after it.
      for (b = 0; b < ABITS; b = b + 1) begin : address
        ERP_SRAM_IN pin (.CLK(RD_CLK[p]), .D(RD_ADDR[p*ABITS+b]));
      end
      ERP_SRAM_IN enable (.CLK(RD_CLK[p]), .D(RD_EN[p]));
      for (b = 0; b < WIDTH; b = b + 1) begin : data
        ERP_SRAM_OUT pin (.CLK(RD_CLK[p]), .Q(RD_DATA[p*WIDTH+b]));
      end
    end else begin : asynchronous
      // The data an access time after the later of the address bits and the last write.
      wire [ABITS:0] joined;
      if (WR_PORTS > 0) begin : written
        ERP_SRAM_STORE store (.CLK(WR_CLK[0]), .Q(joined[0]));
      end else begin : rom
        assign joined[0] = 1'b0;
      end
      for (b = 0; b < ABITS; b = b + 1) begin : address
        ERP_SRAM_JOIN pin (.A(joined[b]), .B(RD_ADDR[p*ABITS+b]), .Y(joined[b+1]));
      end
      for (b = 0; b < WIDTH; b = b + 1) begin : data
        ERP_SRAM_READ pin (.A(joined[ABITS]), .Y(RD_DATA[p*WIDTH+b]));
      end
    end
  end
endmodule
